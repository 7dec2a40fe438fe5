// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_TWO_SCALE_SE_KERNEL_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_TWO_SCALE_SE_KERNEL_H

#include "active_jammer_localization/gp/se_ard_kernel.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief Default long-scale box: variance [1e-2, 1e2], lengthscales [0.1, 10] (feature units). */
ComponentBounds defaultLongBounds();
/** @brief Default short-scale box: variance [1e-3, 1e1], lengthscales [0.005, 0.1] (feature units). */
ComponentBounds defaultShortBounds();

/** @brief Initial values and boxes of TwoScaleSeKernel. */
struct TwoScaleSeParams
{
  int dimension = 3;
  double long_variance = 1.0;       //!< initial s_l^2
  double long_lengthscale = 0.3;    //!< initial l_l, every dimension
  double short_variance = 0.1;      //!< initial s_s^2
  double short_lengthscale = 0.03;  //!< initial l_s, every dimension
  ComponentBounds long_bounds = defaultLongBounds();
  ComponentBounds short_bounds = defaultShortBounds();
};

/**
 * @brief The paper's two-scale kernel (without the white-noise term, which GpRegressor owns):
 *        k = s_l^2 SE-ARD(l_l) + s_s^2 SE-ARD(l_s).
 *
 * Log parameters: [log s_l^2, log l_l (d), log s_s^2, log l_s (d)], the order of scikit-learn's
 * C * RBF(l_l) + C * RBF(l_s) (+ WhiteKernel, whose log noise GpRegressor appends).
 * "Short stays shorter than long" is enforced by disjoint lengthscale boxes: the default short box
 * [0.005, 0.1] and long box [0.1, 10] (feature units; px, py are metres / featureLengthScale()).
 */
class TwoScaleSeKernel : public Kernel
{
public:
  using Params = TwoScaleSeParams;

  /** @throw std::invalid_argument when the boxes overlap (max short lengthscale > min long) or are invalid */
  explicit TwoScaleSeKernel(const Params& params = Params());

  std::unique_ptr<Kernel> clone() const override { return std::make_unique<TwoScaleSeKernel>(*this); }
  std::string name() const override { return "two_scale_se"; }
  int dimension() const override { return long_.dimension(); }
  int numParams() const override { return long_.numParams() + short_.numParams(); }
  Eigen::VectorXd logParams() const override;
  void setLogParams(const Eigen::VectorXd& log_params) override;
  Eigen::VectorXd lowerBounds() const override;
  Eigen::VectorXd upperBounds() const override;
  std::vector<std::string> paramNames() const override;

  Eigen::MatrixXd cross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const override;
  Eigen::VectorXd diag(const Eigen::MatrixXd& X) const override;
  Eigen::MatrixXd gram(KernelWorkspace& ws) const override;
  Eigen::VectorXd contractGradient(const KernelWorkspace& ws, const Eigen::MatrixXd& W) const override;
  /** @brief M features split between the components in proportion to their variances (at least 1 each). */
  SpectralFeatures spectralFeatures(int M, std::mt19937& rng) const override;

  const SeArdKernel& longComponent() const { return long_; }
  const SeArdKernel& shortComponent() const { return short_; }

private:
  SeArdKernel long_;
  SeArdKernel short_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_TWO_SCALE_SE_KERNEL_H
