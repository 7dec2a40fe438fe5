// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/team.h"

#include <stdexcept>

namespace active_jammer_localization
{
namespace evaluation
{
Coordination coordinationFromString(const std::string& name)
{
  if (name == "coordinated")
    return Coordination::kCoordinated;
  if (name == "independent")
    return Coordination::kIndependent;
  throw std::invalid_argument("unknown coordination '" + name + "' (expected coordinated or independent)");
}

const char* coordinationName(Coordination coordination)
{
  return coordination == Coordination::kIndependent ? "independent" : "coordinated";
}

}  // namespace evaluation
}  // namespace active_jammer_localization
