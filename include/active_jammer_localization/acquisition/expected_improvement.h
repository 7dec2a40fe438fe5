// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Expected improvement over the incumbent y* = max reading + xi [dB]:
 *        EI = (mu - y*) Phi(z) + sigma phi(z), z = (mu - y*) / sigma; EI = max(mu - y*, 0) where sigma = 0.
 *        Without readings the incumbent is the largest mean.
 */
class ExpectedImprovement : public AcquisitionFunction
{
public:
  /** @throw std::invalid_argument on a non-finite xi */
  explicit ExpectedImprovement(double xi_db = 0.0);
  std::string name() const override { return "ei"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  double xi_;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H
