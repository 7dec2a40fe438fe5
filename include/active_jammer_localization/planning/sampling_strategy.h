// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_SAMPLING_STRATEGY_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_SAMPLING_STRATEGY_H

#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/planning/types.h"
#include "active_jammer_localization/world/feasible_set.h"

namespace active_jammer_localization
{
namespace planning
{
/** @brief Settings shared by the sampling strategies (paper Sec. 4 defaults). */
struct StrategyParams
{
  int measurements = 2;         //!< b_n: readings per iteration
  double budget_steps = 50.0;   //!< delta: grid steps per iteration (kInfiniteBudget allowed for aucb)
  double lambda_len = 1.0;      //!< A-UCB* travel weight [1/m]; must exceed lambda_info
  double lambda_info = 0.5;     //!< A-UCB* information weight [1/m]; >= 0
  int connectivity = 8;         //!< A-UCB* moves: 8 (no corner cutting) or 4
  /** @brief OMPL planner of aucb / aucb_inf (geometricPlannerNames()): AUCBStar = A-UCB* (paper), or a sampling
   *         planner such as RRTstar on the same objective, for comparison ["AUCBStar"] */
  std::string planner = "AUCBStar";
  double planner_time_limit_s = 1.0;  //!< time limit of a sampling planner per plan [s] (AUCBStar: none) [1]
};

/** @brief Optional per-call overrides of StrategyParams. */
struct StrategyRequest
{
  std::optional<world::Cell> target;   //!< target x_c; absent = argmax of the acquisition over F (aucb)
  std::optional<int> measurements;     //!< b_n for this call
  std::optional<double> budget_steps;  //!< delta for this call
};

/** @brief What the agent does in one BO iteration. */
struct StrategyResult
{
  PlanStatus status = PlanStatus::kOk;
  std::string message;                   //!< why a degenerate case was re-targeted (empty when kOk)
  IndexPath path;                        //!< F indices walked: front() = old agent cell, back() = new agent cell
  std::vector<world::Cell> path_cells;   //!< the same path as cells
  IndexPath waypoints;                   //!< F indices of the b_n measurement cells, in measurement order
  std::vector<world::Cell> waypoint_cells;
  int agent = -1;                        //!< new agent F index
  world::Cell agent_cell;                //!< new agent cell
  int target = -1;                       //!< F index planned to (aucb); -1 for rm/ris
  double length_m = 0.0;                 //!< walked length [m]
  double plan_cost = 0.0;                //!< objective cost of the planner's uncut solution (aucb only)
};

/**
 * @brief A sampling strategy of the BO loop: given the agent cell and the acquisition over F, choose the path and the
 *        b_n measurement cells of this iteration.
 *
 * next() validates the input and fills path_cells/waypoint_cells/agent_cell; subclasses implement plan().
 * Every random choice comes from the rng passed in.
 */
class SamplingStrategy
{
public:
  explicit SamplingStrategy(const StrategyParams& params);
  virtual ~SamplingStrategy() = default;

  /** @brief Factory name: "aucb", "aucb_inf", "rm" or "ris". */
  virtual std::string name() const = 0;
  /** @brief True when next() needs an acquisition map (size |F|). */
  virtual bool needsAcquisition() const = 0;

  /**
   * @param[in] feasible the feasible set F
   * @param[in] agent F index of the agent's cell
   * @param[in] acquisition one value per F index (raw or normalised); may be empty for rm and ris
   * @param[in,out] rng random source
   * @param[in] request per-call overrides
   * @throw std::invalid_argument when agent is not an F index, or the acquisition has the wrong size / non-finite
   *        values when needed, or b_n < 1
   */
  StrategyResult next(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition,
                      std::mt19937& rng, const StrategyRequest& request = StrategyRequest());

  const StrategyParams& params() const { return params_; }
  /** @brief Optional debug/notice stream for degenerate cases (none by default). */
  void setLog(std::ostream* log) { log_ = log; }

protected:
  /** @brief Fill path, waypoints, agent (F indices), status, message; inputs already validated. */
  virtual void plan(const world::FeasibleSet& feasible, int agent, const FeasibleVector& acquisition,
                    std::mt19937& rng, const std::optional<world::Cell>& target, int measurements,
                    double budget_steps, StrategyResult& out) = 0;

  StrategyParams params_;
  std::ostream* log_ = nullptr;
};

using SamplingStrategyPtr = std::unique_ptr<SamplingStrategy>;

/**
 * @brief Strategy by name: "aucb" (A-UCB*, delta = params.budget_steps), "aucb_inf" (A-UCB*, delta = inf),
 *        "rm" (random 4-neighbour walk), "ris" (random i.i.d. cells).
 * @throw std::invalid_argument for an unknown name (the message lists the known ones) or invalid params
 */
SamplingStrategyPtr makeSamplingStrategy(const std::string& name, const StrategyParams& params = StrategyParams());

/** @brief The names makeSamplingStrategy accepts. */
std::vector<std::string> samplingStrategyNames();

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_SAMPLING_STRATEGY_H
