// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H

#include "active_jammer_localization/acquisition/improvement_acquisition.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Expected improvement [dB]: EI = d Phi(d / sigma) + sigma phi(d / sigma), EI = max(d, 0) where sigma = 0
 *        (d = mu - y*, see ImprovementAcquisition).
 */
class ExpectedImprovement : public ImprovementAcquisition
{
public:
  /** @throw std::invalid_argument on a non-finite xi */
  explicit ExpectedImprovement(double xi_db = 0.0) : ImprovementAcquisition(xi_db, "ExpectedImprovement") {}
  std::string name() const override { return "ei"; }

protected:
  double value(double d, double sigma) const override;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_EXPECTED_IMPROVEMENT_H
