// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_GP_REGRESSOR_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_GP_REGRESSOR_H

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

  /** @brief LML of the standardised targets at the current hyperparameters (scikit-learn's convention). */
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

  Eigen::Index size() const { return X_.rows(); }
  const Eigen::MatrixXd& X() const { return X_; }
  const Eigen::VectorXd& y() const { return y_; }
  const Eigen::VectorXd& noiseScale() const { return w_; }
  /** @brief Largest reading in the model [dBm] (-inf without data). */
  double bestObserved() const;

  const FactorStatus& factorStatus() const { return factor_status_; }
  const DataStatus& dataStatus() const { return data_status_; }

  /** @brief The physics mean's source estimate (normalised px, py), if the mean is a LogDistanceMean. */
  std::optional<Eigen::Vector2d> theta() const;

private:
  void filterRows(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w, Eigen::MatrixXd& Xo,
                  Eigen::VectorXd& yo, Eigen::VectorXd& wo);
  void countDuplicates(const Eigen::MatrixXd& Xnew, Eigen::Index existing);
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
