// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Probability of improvement Phi((mu - y*) / sigma) over the incumbent y* = max reading + xi [dB]
 *        (sigma = 0: 1 where mu > y*, else 0). Without readings the incumbent is the largest mean.
 */
class ProbabilityOfImprovement : public AcquisitionFunction
{
public:
  /** @throw std::invalid_argument on a non-finite xi */
  explicit ProbabilityOfImprovement(double xi_db = 0.0);
  std::string name() const override { return "pi"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  double xi_;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H
