// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/make_acquisition.h"

#include <memory>
#include <stdexcept>

#include "active_jammer_localization/acquisition/expected_improvement.h"
#include "active_jammer_localization/acquisition/probability_of_improvement.h"
#include "active_jammer_localization/acquisition/thompson_sampling.h"
#include "active_jammer_localization/acquisition/ucb_acquisition.h"

namespace active_jammer_localization
{
namespace acquisition
{
AcquisitionFunctionPtr makeAcquisition(const std::string& name, double kappa, unsigned int seed)
{
  if (name == "ucb")
  {
    return std::make_unique<UcbAcquisition>(kappa);
  }
  if (name == "ei")
  {
    return std::make_unique<ExpectedImprovement>();
  }
  if (name == "pi")
  {
    return std::make_unique<ProbabilityOfImprovement>();
  }
  if (name == "thompson")
  {
    return std::make_unique<ThompsonSampling>(seed);
  }
  throw std::invalid_argument("makeAcquisition: unknown acquisition '" + name + "' (ucb, ei, pi, thompson)");
}

}  // namespace acquisition
}  // namespace active_jammer_localization
