// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_SE_ARD_KERNEL_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_SE_ARD_KERNEL_H

#include "active_jammer_localization/gp/kernel.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief Box bounds of one SE/Matern component (linear space, feature units). */
struct ComponentBounds
{
  double variance_min = 1e-3;  //!< signal variance s^2 (standardised targets)
  double variance_max = 1e2;
  Eigen::VectorXd lengthscale_min;  //!< per dimension; empty = scalar default below for every dimension
  Eigen::VectorXd lengthscale_max;
  double lengthscale_min_all = 1e-2;
  double lengthscale_max_all = 1e1;
  /** @brief Per-dimension bounds (the vectors if set, else the scalar defaults). */
  Eigen::VectorXd lower(int d) const;
  Eigen::VectorXd upper(int d) const;
};

/**
 * @brief Squared exponential with automatic relevance determination:
 *        k(x, x') = s^2 exp(-0.5 sum_d (x_d - x'_d)^2 / l_d^2).
 *
 * Log parameters: [log s^2, log l_1 .. log l_d] (scikit-learn ConstantKernel * RBF(length_scale=[..])).
 */
class SeArdKernel : public Kernel
{
public:
  /**
   * @param[in] dimension input dimension d (3 for [px, py, z])
   * @param[in] variance initial s^2
   * @param[in] lengthscale initial lengthscale for every dimension [feature units]
   * @param[in] bounds box bounds
   * @throw std::invalid_argument on d < 1, non-positive values or empty bounds
   */
  explicit SeArdKernel(int dimension = 3, double variance = 1.0, double lengthscale = 0.3,
                       const ComponentBounds& bounds = ComponentBounds());

  std::unique_ptr<Kernel> clone() const override { return std::make_unique<SeArdKernel>(*this); }
  std::string name() const override { return "se_ard"; }
  int dimension() const override { return dim_; }
  int numParams() const override { return dim_ + 1; }
  Eigen::VectorXd logParams() const override;
  void setLogParams(const Eigen::VectorXd& log_params) override;
  Eigen::VectorXd lowerBounds() const override { return lower_; }
  Eigen::VectorXd upperBounds() const override { return upper_; }
  std::vector<std::string> paramNames() const override;

  Eigen::MatrixXd cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const override;
  Eigen::VectorXd diag(const Eigen::MatrixXd& X) const override;
  Eigen::MatrixXd gram(KernelWorkspace& ws) const override;
  Eigen::VectorXd contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const override;
  SpectralFeatures spectralFeatures(int M, std::mt19937& rng) const override;

  /** @brief Building blocks for sums of kernels: Gram matrix from squared differences, and its contraction. */
  Eigen::MatrixXd gramFromSqDiff(const std::vector<Eigen::MatrixXd>& sq_diff) const;
  /** @brief Same Gram matrix from the workspace rows (vectorised path when available). */
  Eigen::MatrixXd gramFromRows(const KernelWorkspace& ws) const;
  Eigen::VectorXd contractTerm(const std::vector<Eigen::MatrixXd>& sq_diff, const Eigen::MatrixXd& K,
                               const Eigen::MatrixXd& W) const;

  double variance() const { return variance_; }
  const Eigen::VectorXd& lengthscales() const { return lengthscales_; }

private:
  int dim_;
  double variance_;
  Eigen::VectorXd lengthscales_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_SE_ARD_KERNEL_H
