// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SENSING_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SENSING_H

#include <string>

#include "active_jammer_localization/field/receiver_noise.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Where the agent's receiver reads. */
enum class SensingMode
{
  kWaypoints,  //!< b_n readings per iteration at the plan's waypoints (the paper)
  kPath,       //!< a reading every Sensing::reading_spacing_m along the whole driven path (a streaming receiver)
};

/** @brief "waypoints" or "path". @throw std::invalid_argument naming the value */
SensingMode sensingModeFromString(const std::string& name);
const char* sensingModeName(SensingMode mode);

/** @brief How a trial's agent senses: the mode and the receiver noise of its own readings (D0 stays i.i.d.). */
struct Sensing
{
  SensingMode mode = SensingMode::kWaypoints;
  /** @brief Path sensing: metres between readings along the driven polyline; 0 = one reading per cell step. RIS
   *         does not drive: b_n readings at its sampled cells in both modes. */
  double reading_spacing_m = 0.0;
  field::ReceiverNoiseParams noise;  //!< iid: the scenario's sigma^2 (the paper's draw, unchanged)
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SENSING_H
