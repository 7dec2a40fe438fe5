// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_TYPES_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_TYPES_H

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace active_jammer_localization
{
namespace planning
{
/** @brief A path as F indices (world::FeasibleSet numbering), first = start cell. */
using IndexPath = std::vector<int>;

/** @brief An acquisition (or cost) map over F, one entry per F index. */
using FeasibleVector = Eigen::VectorXd;

/** @brief Budget value meaning "do not cut the path" (delta = inf). */
constexpr double kInfiniteBudget = std::numeric_limits<double>::infinity();

/** @brief Outcome of a grid plan, also used by the sampling strategies. */
enum class PlanStatus
{
  kOk = 0,             //!< planned to the requested target
  kTargetIsStart,      //!< target == start: re-targeted to the best other cell of F
  kTargetOutsideF,     //!< target not in F: snapped to the nearest F cell
  kTargetUnreachable,  //!< target not reachable: planned to the best reachable cell
  kNoMotion,           //!< nothing to plan (|F| == 1, or a strategy that does not move)
  kStartInvalid,       //!< start index not in F: nothing planned
  kTimeout             //!< the termination condition stopped the search
};

/** @brief Short lower-case name of a status ("ok", "target_is_start", ...). */
inline const char* statusName(PlanStatus s)
{
  switch (s)
  {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kTargetIsStart:
      return "target_is_start";
    case PlanStatus::kTargetOutsideF:
      return "target_outside_f";
    case PlanStatus::kTargetUnreachable:
      return "target_unreachable";
    case PlanStatus::kNoMotion:
      return "no_motion";
    case PlanStatus::kStartInvalid:
      return "start_invalid";
    case PlanStatus::kTimeout:
      return "timeout";
  }
  return "unknown";
}

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_TYPES_H
