// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STAR_PLANNER_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STAR_PLANNER_H

#include <cstddef>
#include <string>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/util/ClassForward.h>

#include "active_jammer_localization/planning/grid_search.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
OMPL_CLASS_FORWARD(AucbStarPlanner);

/**
 * @brief A-UCB* (paper Sec. 3.3): exact A* over the feasible grid with the acquisition-aware edge cost.
 *
 * An ompl::base::Planner: use it through SimpleSetup::setPlanner, GridPathPlanner or directly. It needs a
 * SpaceInformation whose space is a GridStateSpace (makeGridSpaceInformation). The cost model is the problem's
 * objective opt_:
 * - an AcquisitionCostObjective is evaluated through its per-cell cost factors (the same numbers its motionCost
 *   returns) with the octile bound minCostFactor() * octile distance as heuristic (consistent on the grid graph,
 *   and at least the objective's motionCostHeuristic);
 * - any other objective goes through opt_->motionCost / combineCosts / isCostBetterThan / motionCostHeuristic
 *   on states preallocated at the cell centres.
 * Without an objective in the problem definition setup() uses an AcquisitionCostObjective built from
 * setAcquisition() and the lambda parameters, or path length when no acquisition was given.
 *
 * Parameters (params()): lambda_len "0.:0.01:100.", lambda_info "0.:0.01:100.", budget_steps "1:1:1000000" (a double;
 * "inf" = no cut) and connectivity "4:4:8". With a finite budget_steps, solve() adds the path cut at that many
 * grid steps as an approximate solution when the goal lies beyond the budget.
 *
 * The search buffers are allocated once per graph and reused by every solve() (generation counters), also across
 * problem definitions; clear() and freeMemory() (also in the destructor) release them.
 */
class AucbStarPlanner : public ompl::base::Planner
{
public:
  explicit AucbStarPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name = "AUCBStar");
  ~AucbStarPlanner() override;

  void setup() override;
  /** @brief Also marks the planner for a new setup(), which takes the new problem's objective. */
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  using ompl::base::Planner::solve;  // keep solve(double seconds) visible next to the override
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /** @brief Acquisition used by setup() to build the default objective (one value per F index). */
  void setAcquisition(const FeasibleVector& acquisition);

  void setLambdaLen(double v);  //!< @throw std::invalid_argument when negative or not finite
  double getLambdaLen() const { return lambda_len_; }
  void setLambdaInfo(double v);  //!< @throw std::invalid_argument when negative or not finite
  double getLambdaInfo() const { return lambda_info_; }
  void setBudgetSteps(double v);  //!< @throw std::invalid_argument when < 1 or NaN; inf = no cut
  double getBudgetSteps() const { return budget_steps_; }
  void setConnectivity(int c);  //!< @throw std::invalid_argument unless 4 or 8
  int getConnectivity() const { return connectivity_; }

  const GridGraphConstPtr& graph() const { return graph_; }
  /** @brief The search core (read access to the last search tree). */
  const GridSearch& search() const { return search_; }

protected:
  void freeMemory();

private:
  void allocateCellStates();
  void invalidateOwnObjective();

  GridGraphConstPtr graph_;
  const GridStateSpace* space_ = nullptr;
  GridSearch search_;
  FeasibleVector acquisition_;         // for the default objective
  ompl::base::OptimizationObjectivePtr opt_;            // the objective in use (set by setup())
  ompl::base::OptimizationObjectivePtr own_objective_;  // the objective setup() built from acquisition_
  FeasibleVector factor_;              // per-cell cost factors of the objective (reused buffer)
  std::vector<ompl::base::State*> cell_states_;  // generic-objective path: one state per F cell
  mutable std::vector<ompl::base::State*> exported_states_;  // owned states handed to PlannerData
  double lambda_len_ = 1.0;
  double lambda_info_ = 0.5;
  double budget_steps_ = kInfiniteBudget;
  int connectivity_ = 8;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_AUCB_STAR_PLANNER_H
