// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_MATERN52_KERNEL_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_MATERN52_KERNEL_H

#include "active_jammer_localization/gp/se_ard_kernel.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief ARD Matern 5/2: k = s^2 (1 + sqrt5 r + 5/3 r^2) exp(-sqrt5 r), r^2 = sum_d (x_d - x'_d)^2 / l_d^2.
 *
 * Log parameters: [log s^2, log l_1 .. log l_d] (scikit-learn C * Matern(nu=2.5, length_scale=[..])).
 */
class Matern52Kernel : public Kernel
{
public:
  explicit Matern52Kernel(int dimension = 3, double variance = 1.0, double lengthscale = 0.3,
                          const ComponentBounds& bounds = ComponentBounds());

  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Matern52Kernel>(*this); }
  std::string name() const override { return "matern52_ard"; }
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
  /** @brief Student-t (nu = 5/2) spectral frequencies. */
  SpectralFeatures spectralFeatures(int M, std::mt19937& rng) const override;

private:
  int dim_;
  double variance_;
  Eigen::VectorXd lengthscales_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_MATERN52_KERNEL_H
