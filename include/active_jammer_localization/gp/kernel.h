// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_H

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Random Fourier features of a stationary kernel: k(x, x') ~= phi(x)^T phi(x') with
 *        phi_j(x) = amplitude_j * sqrt(2) * cos(frequencies.row(j) . x + phases_j).
 *
 * Used for (approximate) joint prior samples over many query rows (Thompson sampling).
 */
struct SpectralFeatures
{
  Eigen::MatrixXd frequencies;  //!< M x d spectral frequencies [1/feature unit]
  Eigen::VectorXd phases;       //!< M phases, uniform in [0, 2 pi)
  Eigen::VectorXd amplitudes;   //!< M amplitudes, sum of squares = prior variance
  /** @brief Feature matrix Phi (rows(X) x M) of the rows of X. */
  Eigen::MatrixXd evaluate(const Eigen::MatrixXd& X) const;
};

/**
 * @brief Per-data-set scratch space for Gram matrices: pairwise squared differences per input dimension
 *        (computed once per data set) and the kernel's cached terms of the last gram() call.
 */
struct KernelWorkspace
{
  Eigen::MatrixXd X;                         //!< the rows (n x d)
  std::vector<Eigen::MatrixXd> sq_diff;      //!< d matrices n x n: (x_pd - x_qd)^2
  std::vector<Eigen::MatrixXd> terms;        //!< kernel-specific cache filled by gram()
  /** @brief Store X and compute sq_diff. */
  void prepare(const Eigen::MatrixXd& rows);
  Eigen::Index size() const { return X.rows(); }
};

/**
 * @brief Covariance function of the GP latent field (no noise term: the noise belongs to GpRegressor).
 *
 * Parameters live in log space (log variance, log lengthscale, ...), in the same order and meaning as
 * scikit-learn's kernel.theta for the equivalent kernel expression, with box bounds in log space.
 * Inputs are feature rows (n x d), d = dimension(); lengthscales are in feature units.
 */
class Kernel
{
public:
  virtual ~Kernel() = default;
  virtual std::unique_ptr<Kernel> clone() const = 0;
  virtual std::string name() const = 0;

  /** @brief Input dimension d the kernel was built for. */
  virtual int dimension() const = 0;
  /** @brief Number of (log-space) parameters. */
  virtual int numParams() const = 0;
  virtual Eigen::VectorXd logParams() const = 0;
  /** @throw std::invalid_argument on wrong size or non-finite values */
  virtual void setLogParams(const Eigen::VectorXd& log_params) = 0;
  virtual Eigen::VectorXd lowerBounds() const = 0;  //!< log space
  virtual Eigen::VectorXd upperBounds() const = 0;  //!< log space
  virtual std::vector<std::string> paramNames() const = 0;

  /** @brief Cross-covariance K(X1, X2), rows(X1) x rows(X2). */
  virtual Eigen::MatrixXd cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const = 0;
  /** @brief Prior variance k(x, x) for every row. */
  virtual Eigen::VectorXd diag(const Eigen::MatrixXd& X) const = 0;

  /**
   * @brief Gram matrix K(X, X) of the workspace's rows; caches the kernel's exp() terms in ws.
   * @param[in,out] ws workspace prepared with ws.prepare(X) (pairwise squared differences)
   */
  virtual Eigen::MatrixXd gram(KernelWorkspace& ws) const = 0;

  /**
   * @brief grad_i = sum_pq W_pq dK_pq / d log_param_i for the Gram matrix of the last gram(ws) call.
   *
   * This is all the LML gradient needs (grad LML = 0.5 sum (alpha alpha^T - K^-1) .* dK); it shares the
   * exp() terms with gram() and never stores n x n x p derivative tensors.
   * @param[in] W symmetric n x n weight matrix
   */
  virtual Eigen::VectorXd contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const = 0;

  /** @brief Random Fourier features with M frequencies (throws std::logic_error if unsupported). */
  virtual SpectralFeatures spectralFeatures(int M, std::mt19937& rng) const = 0;

  /** @brief Draw log parameters uniformly inside the bounds (random restarts). */
  virtual Eigen::VectorXd sampleLogParams(std::mt19937& rng) const;
};

using KernelPtr = std::unique_ptr<Kernel>;

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_H
