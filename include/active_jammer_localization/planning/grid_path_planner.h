// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_PATH_PLANNER_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_PATH_PLANNER_H

#include <cstddef>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "active_jammer_localization/planning/grid_graph.h"
#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
/** @brief Settings of GridPathPlanner. */
struct GridPlannerParams
{
  std::string planner = "AUCBStar";  //!< a geometricPlannerNames() entry
  double lambda_len = 1.0;           //!< objective travel weight [1/m]; > lambda_info
  double lambda_info = 0.5;          //!< objective information weight [1/m]; >= 0
  int connectivity = 8;              //!< AUCBStar's moves, 4 or 8 (sampling planners move freely in F)
  /** @brief Time limit of a sampling planner per plan() [s] (AUCBStar is exact and runs to completion) [1] */
  double time_limit_s = 1.0;
};

/** @brief Result of GridPathPlanner::plan(). */
struct GridPlan
{
  ompl::base::PlannerStatus status;  //!< what solve() returned
  bool exact = false;                //!< the path reaches the goal cell
  /** @brief F indices start .. end, 8-connected without corner cutting (toCellPath); {start} without a solution. */
  IndexPath path;
  double cost = 0.0;                 //!< objective cost of the planner's solution path (0 without one)
  std::size_t expansions = 0;        //!< vertices AUCBStar expanded (0 for the other planners)
};

/**
 * @brief Plans between two cells of F through ompl::base::Planner::solve(): a ProblemDefinition with start = the
 *        start cell's centre, goal = the goal cell's centre, and an AcquisitionCostObjective of the given acquisition.
 *
 * AUCBStar (AucbStarPlanner) gets the objective without motion-cost interpolation (its exact per-cell costs) and no
 * time limit; any other planner of makeGeometricPlanner() gets the same objective with the cost integrated along its
 * continuous motions and a timed termination condition (time_limit_s). The solution is turned into the cell path the
 * robot drives with toCellPath(). AUCBStar keeps one planner instance (its search buffers are reused); a sampling
 * planner gets a fresh instance per plan, since its tree belongs to one objective.
 */
class GridPathPlanner
{
public:
  /** @throw std::invalid_argument on an unknown planner name (listing the known ones), an empty graph or bad values */
  GridPathPlanner(GridGraphConstPtr graph, const GridPlannerParams& params);

  /**
   * @param[in] start F index of the start cell
   * @param[in] goal F index of the goal cell (start == goal gives path {start} without planning)
   * @param[in] acquisition one value per F index, raw or normalised (normalised over F by the objective)
   * @throw std::invalid_argument on an index outside F, a size mismatch or non-finite values
   */
  GridPlan plan(int start, int goal, const FeasibleVector& acquisition);

  const GridPlannerParams& params() const { return params_; }
  const GridGraphConstPtr& graph() const { return graph_; }
  const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }
  /** @brief The planner of the last plan() (for getPlannerData() in rviz or tests). */
  const ompl::base::PlannerPtr& planner() const { return planner_; }
  /** @brief True for AUCBStar. */
  bool exact() const { return aucb_; }

private:
  GridGraphConstPtr graph_;
  GridPlannerParams params_;
  ompl::base::SpaceInformationPtr si_;
  ompl::base::PlannerPtr planner_;
  bool aucb_ = false;
  bool planner_used_ = false;
  ompl::base::ScopedState<> start_state_;
  ompl::base::ScopedState<> goal_state_;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_PATH_PLANNER_H
