// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/propagation_params.h"

#include <stdexcept>

namespace active_jammer_localization
{
namespace field
{
PropagationParams PropagationParams::fromScenario(const world::Scenario& scenario)
{
  if (!scenario.jammer)
    throw std::invalid_argument("PropagationParams::fromScenario: scenario '" + scenario.name +
                                "' has no `jammer`");
  PropagationParams p;
  p.tx_position = scenario.jammer->position;
  p.tx_power_dbm = scenario.jammer->tx_power_dbm;
  p.frequency_hz = scenario.jammer->frequency_hz;
  p.receiver_height_m = scenario.measurement.receiver_height;
  return p;
}

}  // namespace field
}  // namespace active_jammer_localization
