// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H

#include "active_jammer_localization/acquisition/improvement_acquisition.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Probability of improvement Phi(d / sigma) [-] (sigma = 0: 1 where d > 0, else 0), d = mu - y*
 *        (see ImprovementAcquisition).
 */
class ProbabilityOfImprovement : public ImprovementAcquisition
{
public:
  /** @throw std::invalid_argument on a non-finite xi */
  explicit ProbabilityOfImprovement(double xi_db = 0.0) : ImprovementAcquisition(xi_db, "ProbabilityOfImprovement") {}
  std::string name() const override { return "pi"; }

protected:
  double value(double d, double sigma) const override;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_PROBABILITY_OF_IMPROVEMENT_H
