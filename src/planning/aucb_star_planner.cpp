// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/aucb_star_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/path_budget.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
constexpr double kSqrt2 = 1.41421356237309504880;

/**
 * Fast cost model: per-cell cost factors f(k) (the objective's stateCost at the cell centre), trapezoid edge costs
 * (f(a) + f(b)) / 2 * |a - b| and the octile (8-conn.) or Manhattan (4-conn.) distance times the smallest factor
 * as heuristic. Octile/Manhattan are the exact obstacle-free grid distances, so the bound is consistent and never
 * below the Euclidean one of AcquisitionCostObjective::motionCostHeuristic.
 */
struct FactorPolicy
{
  const double* factor;
  const GridGraph* graph;
  double half_orth;   // 0.5 * resolution
  double half_diag;   // 0.5 * resolution * sqrt(2)
  double h_orth;      // min factor * resolution
  double h_diag_extra;  // min factor * resolution * (sqrt(2) - 1)
  bool four;
  int goal_i;
  int goal_j;
  bool use_heuristic;

  double identity() const { return 0.0; }
  double edge(int a, int b, bool diagonal) const { return (diagonal ? half_diag : half_orth) * (factor[a] + factor[b]); }
  double heuristic(int k) const
  {
    if (!use_heuristic)
      return 0.0;
    const int dx = std::abs(graph->cellI(k) - goal_i);
    const int dy = std::abs(graph->cellJ(k) - goal_j);
    if (four)
      return h_orth * (dx + dy);
    return dx > dy ? h_orth * dx + h_diag_extra * dy : h_orth * dy + h_diag_extra * dx;
  }
  double combine(double a, double b) const { return a + b; }
  bool better(double a, double b) const { return a < b; }
};

FactorPolicy makeFactorPolicy(const GridGraph& graph, const double* factor, double min_factor, int connectivity,
                              int goal)
{
  const double res = graph.resolution();
  FactorPolicy p;
  p.factor = factor;
  p.graph = &graph;
  p.half_orth = 0.5 * res;
  p.half_diag = 0.5 * res * kSqrt2;
  p.h_orth = min_factor * res;
  p.h_diag_extra = min_factor * res * (kSqrt2 - 1.0);
  p.four = connectivity == 4;
  p.use_heuristic = goal >= 0;
  p.goal_i = goal >= 0 ? graph.cellI(goal) : 0;
  p.goal_j = goal >= 0 ? graph.cellJ(goal) : 0;
  return p;
}

/** Generic cost model: everything through the OMPL objective, on states preallocated at the cell centres. */
struct ObjectivePolicy
{
  const ob::OptimizationObjective* opt;
  const std::vector<ob::State*>* states;
  const ob::State* goal;  // nullptr: no heuristic (several goals)

  double identity() const { return opt->identityCost().value(); }
  double edge(int a, int b, bool /*diagonal*/) const { return opt->motionCost((*states)[a], (*states)[b]).value(); }
  double heuristic(int k) const
  {
    return goal != nullptr ? opt->motionCostHeuristic((*states)[k], goal).value() : opt->identityCost().value();
  }
  double combine(double a, double b) const { return opt->combineCosts(ob::Cost(a), ob::Cost(b)).value(); }
  bool better(double a, double b) const { return opt->isCostBetterThan(ob::Cost(a), ob::Cost(b)); }
};

void checkNonNegativeFinite(double v, const char* name)
{
  if (!std::isfinite(v) || v < 0.0)
    throw std::invalid_argument(std::string("AucbStarPlanner: ") + name + " must be finite and >= 0, got " +
                                std::to_string(v));
}
}  // namespace

AucbStarPlanner::AucbStarPlanner(const ob::SpaceInformationPtr& si, const std::string& name) : ob::Planner(si, name)
{
  space_ = &requireGridSpace(si, "AucbStarPlanner");
  graph_ = space_->graph();
  search_.setGraph(graph_);

  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = false;
  specs_.multithreaded = false;

  declareParam<double>("lambda_len", this, &AucbStarPlanner::setLambdaLen, &AucbStarPlanner::getLambdaLen,
                       "0.:0.01:100.");
  declareParam<double>("lambda_info", this, &AucbStarPlanner::setLambdaInfo, &AucbStarPlanner::getLambdaInfo,
                       "0.:0.01:100.");
  declareParam<double>("budget_steps", this, &AucbStarPlanner::setBudgetSteps, &AucbStarPlanner::getBudgetSteps,
                       "1:1:1000000");
  declareParam<int>("connectivity", this, &AucbStarPlanner::setConnectivity, &AucbStarPlanner::getConnectivity,
                    "4:4:8");
}

AucbStarPlanner::~AucbStarPlanner()
{
  freeMemory();
}

void AucbStarPlanner::setLambdaLen(double v)
{
  checkNonNegativeFinite(v, "lambda_len");
  lambda_len_ = v;
  invalidateOwnObjective();
}

void AucbStarPlanner::setLambdaInfo(double v)
{
  checkNonNegativeFinite(v, "lambda_info");
  lambda_info_ = v;
  invalidateOwnObjective();
}

void AucbStarPlanner::setBudgetSteps(double v)
{
  if (std::isnan(v) || v < 1.0)
    throw std::invalid_argument("AucbStarPlanner: budget_steps must be >= 1 or inf, got " + std::to_string(v));
  budget_steps_ = v;
}

void AucbStarPlanner::setConnectivity(int c)
{
  if (c != 4 && c != 8)
    throw std::invalid_argument("AucbStarPlanner: connectivity must be 4 or 8, got " + std::to_string(c));
  connectivity_ = c;
}

void AucbStarPlanner::setAcquisition(const FeasibleVector& acquisition)
{
  if (static_cast<std::size_t>(acquisition.size()) != graph_->size())
    throw std::invalid_argument("AucbStarPlanner::setAcquisition: " + std::to_string(acquisition.size()) +
                                " values for " + std::to_string(graph_->size()) + " feasible cells");
  acquisition_ = acquisition;
  invalidateOwnObjective();
}

void AucbStarPlanner::invalidateOwnObjective()
{
  // The objective setup() built from the map and the lambdas is stale: have checkValidity() rebuild it.
  if (own_objective_ && pdef_ && pdef_->getOptimizationObjective() == own_objective_)
    setup_ = false;
}

void AucbStarPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef)
{
  Planner::setProblemDefinition(pdef);
  setup_ = false;  // opt_ belongs to the previous problem
}

void AucbStarPlanner::setup()
{
  Planner::setup();
  if (!pdef_)
  {
    OMPL_INFORM("%s: problem definition is not set, deferring setup completion", getName().c_str());
    setup_ = false;
    return;
  }
  const ob::OptimizationObjectivePtr& given = pdef_->getOptimizationObjective();
  if (given && given != own_objective_)
  {
    opt_ = given;
  }
  else if (acquisition_.size() > 0)
  {
    try
    {
      own_objective_ = std::make_shared<AcquisitionCostObjective>(si_, acquisition_, lambda_len_, lambda_info_);
    }
    catch (const std::invalid_argument& e)
    {
      OMPL_ERROR("%s: %s", getName().c_str(), e.what());
      setup_ = false;
      return;
    }
    opt_ = own_objective_;
    pdef_->setOptimizationObjective(opt_);
  }
  else
  {
    OMPL_INFORM("%s: no optimization objective and no acquisition map; defaulting to path length",
                getName().c_str());
    opt_ = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
    pdef_->setOptimizationObjective(opt_);
  }
  setup_ = true;
}

void AucbStarPlanner::allocateCellStates()
{
  if (cell_states_.size() == graph_->size())
    return;
  for (ob::State* s : cell_states_)
    si_->freeState(s);
  cell_states_.resize(graph_->size());
  for (std::size_t k = 0; k < cell_states_.size(); ++k)
  {
    cell_states_[k] = si_->allocState();
    space_->setIndex(cell_states_[k], static_cast<int>(k));
  }
}

ob::PlannerStatus AucbStarPlanner::solve(const ob::PlannerTerminationCondition& ptc)
{
  checkValidity();
  // A* keeps no tree between calls: every solve() starts from all the problem's start and goal states again.
  pis_.restart();

  int start = -1;
  while (const ob::State* st = pis_.nextStart())
  {
    start = space_->indexOf(st);
    if (start >= 0)
      break;
  }
  if (start < 0)
  {
    OMPL_ERROR("%s: no start state inside the feasible set", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }

  std::vector<int> goals;
  const ob::State* gs = pis_.nextGoal(ptc);
  while (gs != nullptr && goals.size() < 4096)
  {
    const int k = space_->indexOf(gs);
    if (k >= 0)
      goals.push_back(k);
    gs = pis_.haveMoreGoalStates() ? pis_.nextGoal() : nullptr;
  }
  if (goals.empty())
  {
    OMPL_ERROR("%s: no goal state inside the feasible set", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  std::sort(goals.begin(), goals.end());
  goals.erase(std::unique(goals.begin(), goals.end()), goals.end());
  const int single_goal = goals.size() == 1 ? goals.front() : -1;
  auto is_goal = [&goals, single_goal](int k) {
    return single_goal >= 0 ? k == single_goal : std::binary_search(goals.begin(), goals.end(), k);
  };
  auto stop = [&ptc]() { return ptc(); };

  SearchOutcome res;
  const auto* aco = dynamic_cast<const AcquisitionCostObjective*>(opt_.get());
  if (aco != nullptr && !aco->isMotionCostInterpolationEnabled())
  {
    // Same numbers as aco->motionCost(), without OMPL states: one factor per cell, the trapezoid rule per edge.
    factor_.resize(static_cast<Eigen::Index>(graph_->size()));
    for (Eigen::Index k = 0; k < factor_.size(); ++k)
      factor_[k] = aco->costFactor(static_cast<int>(k));
    res = search_.run(start, connectivity_,
                      makeFactorPolicy(*graph_, factor_.data(), aco->minCostFactor(), connectivity_, single_goal),
                      is_goal, stop);
  }
  else
  {
    allocateCellStates();
    ObjectivePolicy policy{opt_.get(), &cell_states_, single_goal >= 0 ? cell_states_[single_goal] : nullptr};
    res = search_.run(start, connectivity_, policy, is_goal, stop);
  }

  // Pick the end vertex: the goal, or (unreachable / stopped) the expanded vertex closest to a goal.
  int end = res.goal;
  double difference = 0.0;
  if (!res.reached)
  {
    double best = std::numeric_limits<double>::infinity();
    // Bounded work: measure against at most 64 of the goal states.
    const std::size_t probe = std::min<std::size_t>(goals.size(), 64);
    for (int k : search_.expanded())
      for (std::size_t q = 0; q < probe; ++q)
      {
        const int g = goals[q * goals.size() / probe];
        const double d = std::hypot(graph_->centerX(k) - graph_->centerX(g), graph_->centerY(k) - graph_->centerY(g));
        if (d < best)
        {
          best = d;
          end = k;
        }
      }
    difference = best;
    if (res.stopped && end == start)
      return ob::PlannerStatus::TIMEOUT;
  }

  IndexPath cells = search_.pathTo(end);
  bool approximate = !res.reached;
  if (std::isfinite(budget_steps_) && cells.size() - 1 > budget_steps_)
  {
    const int goal_of_cut = end;
    cells = cutPath(cells, budget_steps_);
    approximate = true;
    difference = std::hypot(graph_->centerX(cells.back()) - graph_->centerX(goal_of_cut),
                            graph_->centerY(cells.back()) - graph_->centerY(goal_of_cut));
  }

  auto path = std::make_shared<og::PathGeometric>(si_);
  ob::State* tmp = si_->allocState();
  for (int k : cells)
  {
    space_->setIndex(tmp, k);
    path->append(tmp);
  }
  si_->freeState(tmp);

  const ob::Cost cost = path->cost(opt_);
  ob::PlannerSolution psol(path);
  psol.setPlannerName(getName());
  if (approximate)
    psol.setApproximate(difference);
  psol.setOptimized(opt_, cost, opt_->isSatisfied(cost));
  // No log line per solve: the BO loop plans every iteration (search().expanded() and getPlannerData() tell more).
  pdef_->addSolutionPath(psol);
  return {approximate ? ob::PlannerStatus::APPROXIMATE_SOLUTION : ob::PlannerStatus::EXACT_SOLUTION};
}

void AucbStarPlanner::clear()
{
  Planner::clear();
  freeMemory();
}

void AucbStarPlanner::freeMemory()
{
  search_.freeMemory();
  for (ob::State* s : cell_states_)
    si_->freeState(s);
  cell_states_.clear();
  for (ob::State* s : exported_states_)
    si_->freeState(s);
  exported_states_.clear();
}

void AucbStarPlanner::getPlannerData(ob::PlannerData& data) const
{
  Planner::getPlannerData(data);
  const int start = search_.lastStart();
  if (start < 0 || search_.expanded().empty())
    return;
  for (ob::State* s : exported_states_)
    si_->freeState(s);
  exported_states_.clear();
  // One state per vertex of the last search tree (expanded vertices), owned by the planner until clear().
  std::vector<ob::State*> state_of(graph_->size(), nullptr);
  auto stateOf = [&](int k) {
    if (state_of[k] == nullptr)
    {
      state_of[k] = si_->allocState();
      space_->setIndex(state_of[k], k);
      exported_states_.push_back(state_of[k]);
    }
    return state_of[k];
  };
  data.addStartVertex(ob::PlannerDataVertex(stateOf(start)));
  for (int k : search_.expanded())
  {
    const int p = search_.parentOf(k);
    if (p >= 0)
      data.addEdge(ob::PlannerDataVertex(stateOf(p)), ob::PlannerDataVertex(stateOf(k)));
  }
}

}  // namespace planning
}  // namespace active_jammer_localization
