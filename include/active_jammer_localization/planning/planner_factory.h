// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_PLANNER_FACTORY_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_PLANNER_FACTORY_H

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace active_jammer_localization
{
namespace planning
{
/** @brief Name of AucbStarPlanner in the factory (its OMPL name). */
extern const char* const kAucbStarName;

/**
 * @brief The planner names makeGeometricPlanner() accepts: "AUCBStar" first, then OMPL's geometric planners by class
 *        name, ompl::geometric::<name> (asymptotically optimal ones first: RRTstar, PRMstar, LazyPRMstar, BITstar, ...).
 */
const std::vector<std::string>& geometricPlannerNames();

/** @throw std::invalid_argument naming the value and listing geometricPlannerNames() when name is not one of them */
void checkGeometricPlannerName(const std::string& name);

/**
 * @brief A new planner by name on si, with OMPL's default settings (AUCBStar: lambda 1 / 0.5, 8-connectivity).
 * @param[in] si a set-up SpaceInformation (makeGridSpaceInformation for AUCBStar)
 * @throw std::invalid_argument for an unknown name (see checkGeometricPlannerName)
 */
ompl::base::PlannerPtr makeGeometricPlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_PLANNER_FACTORY_H
