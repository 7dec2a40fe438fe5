// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TEAM_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TEAM_H

#include <string>

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief How the robots of a team plan within one iteration. */
enum class Coordination
{
  kCoordinated,  //!< each robot knows what the robots before it committed to (JammerLocalizer::commit())
  kIndependent,  //!< each robot plans on the shared model alone (they may pick the same target)
};

/** @brief "coordinated" or "independent". @throw std::invalid_argument naming the value */
Coordination coordinationFromString(const std::string& name);
const char* coordinationName(Coordination coordination);

/** @brief The robots of a trial (ajl_eval --robots, --coordination). */
struct Team
{
  int robots = 1;  //!< distinct start cells drawn from the trial seed; robot 0 starts where a lone robot would
  Coordination coordination = Coordination::kCoordinated;
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TEAM_H
