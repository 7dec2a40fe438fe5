// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_ZERO_MEAN_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_ZERO_MEAN_H

#include "active_jammer_localization/gp/mean_function.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief m = 0 on standardised targets (the paper): the prior mean is the sample mean of y. No parameters. */
class ZeroMean : public MeanFunction
{
public:
  std::unique_ptr<MeanFunction> clone() const override { return std::make_unique<ZeroMean>(*this); }
  std::string name() const override { return "zero"; }
  int numParams() const override { return 0; }
  Eigen::VectorXd params() const override { return Eigen::VectorXd(); }
  /** @throw std::invalid_argument unless params is empty */
  void setParams(const Eigen::VectorXd& params) override;
  Eigen::VectorXd lowerBounds() const override { return Eigen::VectorXd(); }
  Eigen::VectorXd upperBounds() const override { return Eigen::VectorXd(); }
  std::vector<std::string> paramNames() const override { return {}; }
  Eigen::VectorXd value(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;
  Eigen::MatrixXd gradient(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_ZERO_MEAN_H
