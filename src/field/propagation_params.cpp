// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/propagation_params.h"

namespace active_jammer_localization
{
namespace field
{
PropagationParams PropagationParams::fromScenario(const world::Scenario& scenario, const Jammer& jammer)
{
  PropagationParams p;
  p.tx_position = jammer.position;
  p.tx_power_dbm = jammer.tx_power_dbm;
  p.frequency_hz = jammer.frequency_hz;
  p.receiver_height_m = scenario.measurement.receiver_height;
  return p;
}

}  // namespace field
}  // namespace active_jammer_localization
