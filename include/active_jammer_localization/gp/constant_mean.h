// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_CONSTANT_MEAN_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_CONSTANT_MEAN_H

#include "active_jammer_localization/gp/mean_function.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief m = c, c in standardised units (box [-3, 3] by default), fitted by LML. */
class ConstantMean : public MeanFunction
{
public:
  /** @throw std::invalid_argument unless lower <= c <= upper, all finite */
  explicit ConstantMean(double c = 0.0, double lower = -3.0, double upper = 3.0);
  std::unique_ptr<MeanFunction> clone() const override { return std::make_unique<ConstantMean>(*this); }
  std::string name() const override { return "constant"; }
  int numParams() const override { return 1; }
  Eigen::VectorXd params() const override;
  /** @throw std::invalid_argument unless params is one finite value */
  void setParams(const Eigen::VectorXd& params) override;
  Eigen::VectorXd lowerBounds() const override;
  Eigen::VectorXd upperBounds() const override;
  std::vector<std::string> paramNames() const override { return {"c"}; }
  Eigen::VectorXd value(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;
  Eigen::MatrixXd gradient(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;

private:
  double c_, lower_, upper_;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_CONSTANT_MEAN_H
