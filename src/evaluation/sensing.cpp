// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/sensing.h"

#include <stdexcept>

namespace active_jammer_localization
{
namespace evaluation
{
SensingMode sensingModeFromString(const std::string& name)
{
  if (name == "waypoints")
    return SensingMode::kWaypoints;
  if (name == "path")
    return SensingMode::kPath;
  throw std::invalid_argument("unknown sensing mode '" + name + "' (expected waypoints or path)");
}

const char* sensingModeName(SensingMode mode)
{
  return mode == SensingMode::kPath ? "path" : "waypoints";
}

}  // namespace evaluation
}  // namespace active_jammer_localization
