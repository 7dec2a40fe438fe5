// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_GP_REGRESSOR_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_GP_REGRESSOR_H

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/kernel.h"
#include "active_jammer_localization/gp/mean_function.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief Noise model and numerical settings of GpRegressor. Defaults in brackets. */
struct GpParams
{
  double noise_variance = 0.05;  //!< initial white-noise variance s_n^2 of the standardised targets [0.05]
  double noise_min = 1e-6;       //!< bounds of s_n^2 [1e-6, 1] (standardised units)
  double noise_max = 1.0;
  bool fit_noise = true;         //!< s_n^2 is a hyperparameter (else fixed) [true]
  double alpha = 1e-10;          //!< fixed extra diagonal, as scikit-learn's alpha [1e-10]
  bool standardize = true;       //!< y_std = (y - mean) / std at every fit() (the paper) [true]
  double jitter_start = 1e-10;   //!< first jitter added on Cholesky failure, relative to mean(diag K) [1e-10]
  int jitter_steps = 8;          //!< jitter x 10 per step, then eigenvalue clamping [8]
};

/** @brief How the last factorisation of K + noise succeeded. */
enum class Decomposition
{
  kNone,       //!< no data
  kLlt,        //!< plain Cholesky
  kLltJitter,  //!< Cholesky after adding jitter (FactorStatus::jitter)
  kEigenClamp, //!< last resort: eigenvalues clamped to jitter_max, then Cholesky of the repaired matrix
};

struct FactorStatus
{
  Decomposition decomposition = Decomposition::kNone;
  double jitter = 0.0;  //!< absolute jitter added to the diagonal (standardised units)
};

/** @brief Counters of data hygiene since construction (cumulative over fit() and addPoints()). */
struct DataStatus
{
  long accepted = 0;           //!< readings in the model
  long rejected_nonfinite = 0; //!< NaN/inf targets or features, or non-positive/non-finite noise scales (never enter)
  long duplicates = 0;         //!< readings at a feature row already present (kept; noise separates them)
  bool constant_targets = false;  //!< std(y) ~ 0 at the last fit(): scale set to 1
  std::string last_warning;    //!< human-readable text of the last rejection
};

/**
 * @brief What rows that each merge several readings at one input (MergedReadings) leave out of the LML, and the
 *        standardisation of the readings behind them. With these terms the LML of the merged rows and its gradient
 *        equal those of the readings themselves (exactly for GpParams::alpha = 0), and so does the posterior.
 *
 * Readings y_i = f(x_c) + e_i, e_i ~ N(0, s_n^2 w_i), at one input x_c are one row with the precision-weighted mean
 * ybar_c and noise scale w_c = 1 / sum_i 1/w_i; the LML of the readings is that of the rows plus
 * sum_c [-(k_c - 1)/2 log(2 pi s_n^2) + 1/2 log w_c - 1/2 sum_i log w_i - SS_c / (2 s_n^2)],
 * SS_c = sum_i (y_i - ybar_c)^2 / w_i in standardised units.
 */
struct ReplicateTerms
{
  TargetScaling scaling;     //!< standardisation of the readings (their mean and std, not the rows')
  long extra_readings = 0;   //!< readings - rows (sum_c k_c - 1)
  double log_scale = 0.0;    //!< sum_c (1/2 log w_c - 1/2 sum_i log w_i)
  double scatter_db2 = 0.0;  //!< sum_c SS_c in dB units [dB^2] (divided by scale^2 for the LML)
};

/**
 * @brief Exact GP regression y = m(x) + f(x) + e, f ~ GP(0, k), e_i ~ N(0, s_n^2 w_i + alpha) on standardised targets.
 *
 * w_i is a per-reading noise scale (1 for ordinary readings, larger for readings at the receiver floor: see
 * floor_readings.h). The hyperparameter vector is [kernel log params, log s_n^2 (if fitted), mean params].
 * fit() conditions on data with the current hyperparameters (HyperparameterFitter optimises them), addPoints()
 * extends the Cholesky factor in O(n^2) per point with hyperparameters and scaling fixed.
 * predict() is batched over all query rows (one matrix-matrix product and one triangular solve).
 */
class GpRegressor
{
public:
  /** @param[in] kernel covariance (default: TwoScaleSeKernel on d = 3), mean (default: ZeroMean) */
  explicit GpRegressor(KernelPtr kernel = nullptr, MeanFunctionPtr mean = nullptr, const GpParams& params = GpParams());
  GpRegressor(const GpRegressor& other);
  GpRegressor& operator=(const GpRegressor& other);
  GpRegressor(GpRegressor&&) noexcept = default;
  GpRegressor& operator=(GpRegressor&&) noexcept = default;

  /**
   * @brief Replace the data and condition on it with the current hyperparameters; recomputes the scaling.
   * @param[in] X n x d feature rows; y n targets [dBm]; noise_scale n weights w_i > 0 (empty = all 1)
   * Rows with a non-finite target, feature or weight are dropped and counted in dataStatus().
   * @throw std::invalid_argument on inconsistent sizes or wrong feature dimension
   */
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale = Eigen::VectorXd());
  /**
   * @brief fit() on rows that merge several readings each (MergedReadings::rows()): the scaling is
   *        replicates.scaling, and the LML and its gradient include the replicates' terms, so both equal those of the
   *        readings themselves. addPoints() afterwards keeps the terms (appended rows are single readings).
   * @throw std::invalid_argument as fit(), or on a non-positive scale
   */
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale,
           const ReplicateTerms& replicates);

  /** @brief Add readings; O(n^2) per row rank-extension of the factor, hyperparameters and scaling unchanged. */
  void addPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                 const Eigen::VectorXd& noise_scale = Eigen::VectorXd());

  /**
   * @brief Posterior mean [dBm] and variance [dB^2] of the latent field f (without observation noise
   *        unless include_noise) at every query row. Without data: the prior.
   */
  void predict(const Eigen::MatrixXd& Xq, Eigen::VectorXd& mean, Eigen::VectorXd& variance,
               bool include_noise = false) const;
  Eigen::VectorXd predictMean(const Eigen::MatrixXd& Xq) const;

  /**
   * @brief One approximate joint posterior sample [dBm] over all query rows: pathwise conditioning of a
   *        random-Fourier-feature prior sample (num_features frequencies) on the data.
   */
  Eigen::VectorXd samplePosterior(const Eigen::MatrixXd& Xq, std::mt19937& rng, int num_features = 1024) const;

  /** @brief LML of the standardised targets at the current hyperparameters (scikit-learn's convention; with the
   *         replicate terms of a merged fit()). */
  double logMarginalLikelihood() const { return lml_; }

  /**
   * @brief LML and its analytic gradient at hyperparameters h, on the current data and scaling; does not change
   *        the conditioned state. Returns -inf (gradient zero) if K cannot be factorised even with jitter.
   */
  double lmlAndGradient(const Eigen::VectorXd& h, Eigen::VectorXd* gradient);

  int numHyperparameters() const;
  Eigen::VectorXd hyperparameters() const;
  /** @brief Set h (clamped to the bounds) and re-condition on the current data. */
  void setHyperparameters(const Eigen::VectorXd& h);
  Eigen::VectorXd lowerBounds() const;
  Eigen::VectorXd upperBounds() const;
  std::vector<std::string> hyperparameterNames() const;
  /** @brief Random hyperparameters for restarts: kernel/noise uniform in the log box, mean from startPoints(). */
  std::vector<Eigen::VectorXd> sampleHyperparameters(int count, std::mt19937& rng) const;

  const Kernel& kernel() const { return *kernel_; }
  const MeanFunction& meanFunction() const { return *mean_; }
  const GpParams& params() const { return params_; }
  /** @brief s_n^2 in standardised units (times scale^2 for dB^2). */
  double noiseVariance() const { return noise_variance_; }
  const TargetScaling& scaling() const { return scaling_; }
  /** @brief The replicate terms of the last fit() (all zero after a plain fit()). */
  const ReplicateTerms& replicates() const { return replicates_; }

  Eigen::Index size() const { return X_.rows(); }
  const Eigen::MatrixXd& X() const { return X_; }
  const Eigen::VectorXd& y() const { return y_; }
  const Eigen::VectorXd& noiseScale() const { return w_; }
  /** @brief Largest reading in the model [dBm] (-inf without data). */
  double bestObserved() const;

  const FactorStatus& factorStatus() const { return factor_status_; }
  const DataStatus& dataStatus() const { return data_status_; }

  /** @brief Whether a reading enters the model: finite features and value, finite noise scale > 0 (the rest is
   *         dropped and counted). */
  static bool validReading(const Eigen::Ref<const Eigen::RowVectorXd>& x, double y, double noise_scale)
  {
    return std::isfinite(y) && x.allFinite() && std::isfinite(noise_scale) && noise_scale > 0.0;
  }

  /** @brief The physics mean's source estimate (normalised px, py), if the mean is a LogDistanceMean. */
  std::optional<Eigen::Vector2d> theta() const;

private:
  void filterRows(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w, Eigen::MatrixXd& Xo,
                  Eigen::VectorXd& yo, Eigen::VectorXd& wo);
  void countDuplicates(const Eigen::MatrixXd& Xnew, Eigen::Index existing);
  /** @brief Replace the data (filtered) without conditioning. */
  void setData(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& noise_scale);
  /** @brief The replicate terms' share of the LML at noise variance s2, and (optional) its d / d log s2. */
  double replicateLml(double s2, double* d_log_s2) const;
  void applyHyperparameters(const Eigen::VectorXd& h);
  /** @brief The hyperparameter box: upper or lower ends (kernel, log noise, mean). */
  Eigen::VectorXd bounds(bool upper) const;
  Eigen::VectorXd noiseDiagonal(const Eigen::VectorXd& w) const;
  /** @brief y_std - m(X) over the data, with the current scaling and mean parameters. */
  Eigen::VectorXd standardizedResidual() const;
  void condition();

  KernelPtr kernel_;
  MeanFunctionPtr mean_;
  GpParams params_;
  double noise_variance_;

  Eigen::MatrixXd X_;
  Eigen::VectorXd y_, w_;
  TargetScaling scaling_;
  ReplicateTerms replicates_;

  // Conditioned state.
  Eigen::MatrixXd L_;             //!< lower Cholesky factor of K + D (LLT paths)
  Eigen::MatrixXd L_inv_;         //!< L^-1 (lower), makes the batched variance a triangular matrix product
  Eigen::VectorXd alpha_;         //!< (K + D)^-1 (y_std - m)
  Eigen::VectorXd v_;             //!< L^-1 (y_std - m)
  double lml_ = 0.0;
  FactorStatus factor_status_;
  DataStatus data_status_;
  KernelWorkspace workspace_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_GP_REGRESSOR_H
