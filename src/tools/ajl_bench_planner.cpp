// SPDX-License-Identifier: BSD-3-Clause
// ajl_bench_planner: A-UCB* (AucbStarPlanner through GridPathPlanner, i.e. solve()) against a plain textbook Dijkstra on the same grid graph
// and against OMPL's RRT* (same space, same objective, time limit) on a ~500 x 500 cell city with a UCB map.
// Benchmark, not a test: it prints the measured figures side by side; the last line is the summary
//   planner_bench: aucb_ms=<median> dijkstra_ms=<median> aucb_vs_dijkstra=<ratio> rrtstar_cost_over_aucb=<ratio>
// Map sources: --scenario DIR (heights.csv obstacles, upsampled to ~500 cells a side; UCB from a GP fitted to noisy
// readings of field.csv) or, without --scenario, a seeded synthetic city with a smooth synthetic UCB-like map.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "active_jammer_localization/acquisition/ucb_acquisition.h"
#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/gp/elapsed.h"
#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/grid_path_planner.h"
#include "active_jammer_localization/planning/grid_search.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "active_jammer_localization/world/world_model.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace world = active_jammer_localization::world;
namespace planning = active_jammer_localization::planning;
namespace gp = active_jammer_localization::gp;
namespace field = active_jammer_localization::field;
namespace acquisition = active_jammer_localization::acquisition;
namespace cli = active_jammer_localization::cli;
using active_jammer_localization::msSince;

namespace
{
struct Options
{
  std::string scenario;
  int upsample = 0;         // 0 = choose so the grid is ~target_cells a side
  int target_cells = 500;
  int synthetic_cells = 500;
  int readings = 75;        // GP readings of field.csv (b0 = 35 plus 20 iterations x b_n = 2)
  int queries = 31;
  int repeats = 5;          // timed runs per query and method; the fastest counts
  int rrt_queries = 5;
  double rrt_time = 1.0;    // [s]
  double lambda_len = 1.0;
  double lambda_info = 0.5;
  unsigned seed = 1;
};

struct BenchMap
{
  std::string source;
  world::GridGeometry geometry;
  std::vector<std::uint8_t> obstacle;
  world::FeasibleSet feasible;
  Eigen::VectorXd ucb;  // over F
};

double median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** Obstacles from the scenario, each cell split into k x k cells; UCB from a GP on noisy field.csv readings. */
BenchMap scenarioMap(const Options& opt)
{
  world::WorldParams wp;
  wp.build_octree = false;
  const world::WorldModel w = world::WorldModel::load(opt.scenario, wp);
  const world::GridGeometry& cg = w.geometry();
  const int k = opt.upsample > 0 ? opt.upsample
                                 : std::max(1, static_cast<int>(std::lround(double(opt.target_cells) /
                                                                            std::max(cg.nx, cg.ny))));
  BenchMap m;
  m.geometry = cg;
  m.geometry.resolution = cg.resolution / k;
  m.geometry.nx = cg.nx * k;
  m.geometry.ny = cg.ny * k;
  m.obstacle.resize(m.geometry.cellCount());
  for (int j = 0; j < m.geometry.ny; ++j)
    for (int i = 0; i < m.geometry.nx; ++i)
      m.obstacle[m.geometry.linear(world::Cell{i, j})] = w.obstacleMask()[cg.linear(world::Cell{i / k, j / k})];
  m.feasible = world::FeasibleSet(m.geometry, m.obstacle);

  // Readings: cells drawn uniformly from the scenario's F, y = field + N(0, noise_variance).
  const field::FieldMapConstPtr field_map = field::GroundTruth::load(w).field();  // a copy: the truth is a temporary
  const field::FieldMap& f = *field_map;
  const world::FeasibleSet& cf = w.feasibleSet();
  std::mt19937 rng(opt.seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cf.size()) - 1);
  std::normal_distribution<double> noise(0.0, std::sqrt(w.scenario().measurement.noise_variance));
  Eigen::MatrixXd X(opt.readings, 3);
  Eigen::VectorXd y(opt.readings);
  for (int r = 0; r < opt.readings; ++r)
  {
    const world::Cell c = cf.cell(pick(rng));
    X.row(r) = w.featuresOf(c);
    y[r] = f.values()[cg.linear(c)] + noise(rng);
  }
  gp::GpRegressor regressor;
  regressor.fit(X, y);
  gp::FitParams fp;
  fp.seed = opt.seed;
  gp::HyperparameterFitter(fp).fit(regressor);

  // Query every fine F cell: its own centre for px, py and the height feature of the coarse cell.
  const double L = w.featureLengthScale();
  Eigen::MatrixXd Q(static_cast<Eigen::Index>(m.feasible.size()), 3);
  for (std::size_t q = 0; q < m.feasible.size(); ++q)
  {
    const world::Cell c = m.feasible.cell(q);
    Q(q, 0) = (m.geometry.centerX(c.i) - cg.origin_x) / L;
    Q(q, 1) = (m.geometry.centerY(c.j) - cg.origin_y) / L;
    Q(q, 2) = w.heightFeatureAt(world::Cell{c.i / k, c.j / k});
  }
  acquisition::UcbAcquisition ucb(2.0);
  m.ucb = ucb.evaluate(regressor, Q);
  char buf[256];
  std::snprintf(buf, sizeof buf, "scenario %s upsampled x%d; UCB (kappa 2) of a GP fitted to %d noisy field.csv readings",
                w.scenario().name.c_str(), k, opt.readings);
  m.source = buf;
  return m;
}

/** A seeded synthetic city: irregular street grid, blocks with courtyards, scattered kiosks; smooth UCB-like map. */
BenchMap syntheticMap(const Options& opt)
{
  BenchMap m;
  const int n = opt.synthetic_cells;
  m.geometry.nx = n;
  m.geometry.ny = n;
  m.geometry.resolution = 2.0;
  m.obstacle.assign(m.geometry.cellCount(), 0);
  std::mt19937 rng(opt.seed);
  std::uniform_int_distribution<int> block(25, 60), street(4, 9), inset(2, 5);
  std::vector<int> xs{0}, ys{0};
  while (xs.back() < n)
    xs.push_back(xs.back() + block(rng) + street(rng));
  while (ys.back() < n)
    ys.push_back(ys.back() + block(rng) + street(rng));
  std::bernoulli_distribution courtyard(0.4);
  for (std::size_t a = 0; a + 1 < xs.size(); ++a)
    for (std::size_t b = 0; b + 1 < ys.size(); ++b)
    {
      const int i0 = xs[a] + inset(rng), i1 = xs[a + 1] - street(rng);
      const int j0 = ys[b] + inset(rng), j1 = ys[b + 1] - street(rng);
      const bool yard = courtyard(rng);
      for (int j = std::max(0, j0); j < std::min(n, j1); ++j)
        for (int i = std::max(0, i0); i < std::min(n, i1); ++i)
        {
          const bool in_yard = yard && i > i0 + 6 && i < i1 - 6 && j > j0 + 6 && j < j1 - 6;
          if (!in_yard)
            m.obstacle[m.geometry.linear(world::Cell{i, j})] = 1;
        }
    }
  std::uniform_int_distribution<int> anywhere(0, n - 1);
  for (int s = 0; s < n; ++s)
  {
    const int i = anywhere(rng), j = anywhere(rng);
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        if (i + di < n && j + dj < n)
          m.obstacle[m.geometry.linear(world::Cell{i + di, j + dj})] = 1;
  }
  m.feasible = world::FeasibleSet(m.geometry, m.obstacle);
  // UCB-like: a few smooth bumps (mean) plus a wavy exploration term (sigma).
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Bump
  {
    double x, y, s, h;
  };
  std::vector<Bump> bumps;
  for (int b = 0; b < 6; ++b)
    bumps.push_back({u(rng) * n, u(rng) * n, (0.05 + 0.15 * u(rng)) * n, 10.0 + 30.0 * u(rng)});
  m.ucb.resize(static_cast<Eigen::Index>(m.feasible.size()));
  for (std::size_t k = 0; k < m.feasible.size(); ++k)
  {
    const world::Cell c = m.feasible.cell(k);
    double v = -100.0 + 4.0 * std::sin(c.i * 0.05) * std::cos(c.j * 0.07);
    for (const Bump& b : bumps)
      v += b.h * std::exp(-0.5 * ((c.i - b.x) * (c.i - b.x) + (c.j - b.y) * (c.j - b.y)) / (b.s * b.s));
    m.ucb[k] = v;
  }
  m.source = "synthetic city " + std::to_string(n) + "x" + std::to_string(n) + " (seed " + std::to_string(opt.seed) +
             ") with a synthetic smooth UCB-like map";
  return m;
}

/**
 * Plain textbook Dijkstra on the same GridGraph and the same edge costs: std::priority_queue with lazy deletion,
 * per-call distance/parent arrays, no heuristic, stops when the goal is settled. Normalises the map per call, as
 * the planner's objective does.
 */
double plainDijkstra(const planning::GridGraph& g, const Eigen::VectorXd& acq, double ll, double li, int start,
                     int goal, std::size_t* settled_out)
{
  const int n = static_cast<int>(g.size());
  const double lo = acq.minCoeff(), hi = acq.maxCoeff();
  std::vector<double> factor(n);
  for (int k = 0; k < n; ++k)
    factor[k] = ll - li * (hi > lo ? (acq[k] - lo) / (hi - lo) : 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> parent(n, -1);
  std::vector<char> done(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[start] = 0.0;
  pq.push({0.0, start});
  const double res = g.resolution(), diag = g.resolution() * std::sqrt(2.0);
  std::size_t settled = 0;
  while (!pq.empty())
  {
    const auto [d, u] = pq.top();
    pq.pop();
    if (done[u])
      continue;
    done[u] = 1;
    ++settled;
    if (u == goal)
      break;
    for (auto e = g.neighbourBegin(u); e < g.neighbourEnd(u, 8); ++e)
    {
      const int v = g.neighbour(e);
      const double c = 0.5 * (e < g.orthogonalEnd(u) ? res : diag) * (factor[u] + factor[v]);
      if (d + c < dist[v])
      {
        dist[v] = d + c;
        parent[v] = u;
        pq.push({dist[v], v});
      }
    }
  }
  *settled_out = settled;
  return dist[goal];
}

/** Our core with a zero heuristic (isolates the heuristic's share of the speed-up). */
struct ZeroHeuristicPolicy
{
  const double* factor;
  double half_orth, half_diag;
  double identity() const { return 0.0; }
  double edge(int a, int b, bool diagonal) const { return (diagonal ? half_diag : half_orth) * (factor[a] + factor[b]); }
  double heuristic(int) const { return 0.0; }
  double combine(double a, double b) const { return a + b; }
  bool better(double a, double b) const { return a < b; }
};

og::PathGeometric toPath(const ob::SpaceInformationPtr& si, const planning::IndexPath& cells)
{
  og::PathGeometric p(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (int k : cells)
  {
    planning::gridSpaceOf(si)->setIndex(s.get(), k);
    p.append(s.get());
  }
  return p;
}

int run(const Options& opt)
{
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto t_load = std::chrono::steady_clock::now();
  BenchMap m = opt.scenario.empty() ? syntheticMap(opt) : scenarioMap(opt);
  std::printf("map: %s\n", m.source.c_str());
  std::size_t obstacles = 0;
  for (auto o : m.obstacle)
    obstacles += o;
  std::printf("grid %d x %d cells at %.2f m, obstacles %.1f %%, |F| = %zu, map built in %.0f ms\n", m.geometry.nx,
              m.geometry.ny, m.geometry.resolution, 100.0 * obstacles / m.obstacle.size(), m.feasible.size(),
              msSince(t_load));

  const auto t_graph = std::chrono::steady_clock::now();
  const auto graph = std::make_shared<const planning::GridGraph>(m.feasible);
  planning::GridPlannerParams planner_params;
  planner_params.lambda_len = opt.lambda_len;
  planner_params.lambda_info = opt.lambda_info;
  auto planner = std::make_shared<planning::GridPathPlanner>(graph, planner_params);
  const ob::SpaceInformationPtr& si = planner->spaceInformation();
  std::printf("graph: %zu directed edges, built in %.1f ms; lambda_len %.3g lambda_info %.3g\n", graph->edgeCount(),
              msSince(t_graph), opt.lambda_len, opt.lambda_info);

  Eigen::Index goal_idx;
  m.ucb.maxCoeff(&goal_idx);
  const int goal = static_cast<int>(goal_idx);
  std::mt19937 rng(opt.seed + 1000);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.feasible.size()) - 1);
  std::vector<int> starts;
  while (static_cast<int>(starts.size()) < opt.queries)
  {
    const int s = pick(rng);
    if (s != goal)
      starts.push_back(s);
  }

  // Warm-up (first-call allocation of the reused buffers), then the timed queries, interleaved per query.
  planner->plan(starts[0], goal, m.ucb);
  std::vector<double> t_aucb, t_dijk, t_core, steps, exp_aucb, exp_dijk;
  double worst_rel = 0.0;
  planning::GridSearch core(graph);
  Eigen::VectorXd factor(m.ucb.size());
  for (int s : starts)
  {
    // Each method runs `repeats` times per query and keeps its fastest run: the machine is shared, and the minimum
    // is the least disturbed estimate of a method's own cost. Methods alternate, so drifts hit all of them alike.
    double best_aucb = 1e300, best_dijk = 1e300, best_core = 1e300, ref = 0.0;
    planning::GridPlan plan;
    std::size_t settled = 0;
    for (int r = 0; r < opt.repeats; ++r)
    {
      auto t0 = std::chrono::steady_clock::now();
      plan = planner->plan(s, goal, m.ucb);
      best_aucb = std::min(best_aucb, msSince(t0));
      t0 = std::chrono::steady_clock::now();
      ref = plainDijkstra(*graph, m.ucb, opt.lambda_len, opt.lambda_info, s, goal, &settled);
      best_dijk = std::min(best_dijk, msSince(t0));
      t0 = std::chrono::steady_clock::now();
      const planning::FeasibleVector a = planning::normalizeAcquisition(m.ucb);
      for (Eigen::Index k = 0; k < a.size(); ++k)
        factor[k] = opt.lambda_len - opt.lambda_info * a[k];
      const ZeroHeuristicPolicy zp{factor.data(), 0.5 * graph->resolution(),
                                   0.5 * graph->resolution() * std::sqrt(2.0)};
      core.run(s, 8, zp, [goal](int k) { return k == goal; }, [] { return false; });
      best_core = std::min(best_core, msSince(t0));
    }
    t_aucb.push_back(best_aucb);
    t_dijk.push_back(best_dijk);
    t_core.push_back(best_core);
    worst_rel = std::max(worst_rel, std::abs(plan.cost - ref) / ref);
    steps.push_back(plan.path.size() - 1);
    exp_aucb.push_back(plan.expansions);
    exp_dijk.push_back(settled);
  }
  std::printf("queries: %d random starts in F -> goal = argmax UCB; median path %.0f steps; A-UCB* cost == Dijkstra "
              "cost to %.1e (max relative difference)\n",
              opt.queries, median(steps), worst_rel);
  std::printf("expansions (median): A-UCB* %.0f, Dijkstra %.0f (of |F| = %zu)\n", median(exp_aucb), median(exp_dijk),
              m.feasible.size());
  std::printf("time per query (median over queries of the fastest of %d runs, ms): A-UCB* %.3f | plain Dijkstra %.3f | own core without heuristic %.3f\n",
              opt.repeats, median(t_aucb), median(t_dijk), median(t_core));

  // RRT* on the same space and objective (cost integrated along the continuous path at quarter-cell steps); the
  // A-UCB* path is costed with the same interpolating objective so both numbers are comparable.
  auto objective = std::make_shared<planning::AcquisitionCostObjective>(si, m.ucb, opt.lambda_len, opt.lambda_info,
                                                                        true);
  std::vector<double> ratios;
  int solved = 0;
  for (int q = 0; q < std::min<int>(opt.rrt_queries, starts.size()); ++q)
  {
    const planning::GridPlan plan = planner->plan(starts[q], goal, m.ucb);
    const double aucb_cost = toPath(si, plan.path).cost(objective).value();
    og::SimpleSetup ss(si);
    ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
    planning::gridSpaceOf(si)->setIndex(s.get(), starts[q]);
    planning::gridSpaceOf(si)->setIndex(g.get(), goal);
    ss.setStartAndGoalStates(s, g, 0.5 * m.geometry.resolution);
    ss.setOptimizationObjective(objective);
    auto rrt = std::make_shared<og::RRTstar>(si);
    ss.setPlanner(rrt);
    const ob::PlannerStatus st = ss.solve(opt.rrt_time);
    double ratio = std::numeric_limits<double>::infinity();
    if (st == ob::PlannerStatus::EXACT_SOLUTION)
    {
      ++solved;
      ratio = ss.getSolutionPath().cost(objective).value() / aucb_cost;
    }
    ratios.push_back(ratio);
    std::printf("rrt* query %d: %s, cost ratio RRT*/A-UCB* %.3f (A-UCB* path %zu steps, cost %.1f)\n", q,
                st.asString().c_str(), ratio, plan.path.size() - 1, aucb_cost);
  }
  std::vector<double> solved_ratios;
  for (double r : ratios)
    if (std::isfinite(r))
      solved_ratios.push_back(r);
  std::printf("rrt*: %d/%zu queries reached the goal within %.1f s each; cost ratio median over all %.3f (unsolved "
              "= inf), over solved %.3f. Ratios < 1 are possible: RRT* paths are any-angle, A-UCB* is optimal on "
              "the 8-connected grid graph\n",
              solved, ratios.size(), opt.rrt_time, median(ratios), median(solved_ratios));

  const double ma = median(t_aucb), md = median(t_dijk);
  std::printf("planner_bench: aucb_ms=%.3f dijkstra_ms=%.3f aucb_vs_dijkstra=%.3f rrtstar_cost_over_aucb=%.3f\n", ma,
              md, ma / md, median(ratios));
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Options opt;
  cli::CommandLine cl("ajl_bench_planner [options]",
                     "A-UCB* against a textbook Dijkstra and OMPL's RRT* on a ~500 x 500 cell city with a UCB map\n"
                     "(a benchmark, not a test; the last line is the summary).");
  cl.options().add_options()
      ("scenario", po::value<std::string>(&opt.scenario)->value_name("DIR"),
       "obstacles and field of this scenario (default: a seeded synthetic city)")
      ("upsample", po::value<int>(&opt.upsample)->default_value(opt.upsample)->value_name("K")
                       ->notifier(cli::atLeast("--upsample", 0)),
       "split each scenario cell into K x K cells; 0 = about --target-cells a side")
      ("target-cells", po::value<int>(&opt.target_cells)->default_value(opt.target_cells)->value_name("N")
                           ->notifier(cli::atLeast("--target-cells", 1)),
       "cells a side of the upsampled scenario")
      ("synthetic-cells", po::value<int>(&opt.synthetic_cells)->default_value(opt.synthetic_cells)->value_name("N")
                              ->notifier(cli::atLeast("--synthetic-cells", 10)),
       "cells a side of the synthetic city")
      ("readings", po::value<int>(&opt.readings)->default_value(opt.readings)->value_name("N")
                       ->notifier(cli::atLeast("--readings", 2)),
       "noisy field.csv readings of the GP behind the UCB map")
      ("queries", po::value<int>(&opt.queries)->default_value(opt.queries)->value_name("N")
                      ->notifier(cli::atLeast("--queries", 1)),
       "random start cells")
      ("repeats", po::value<int>(&opt.repeats)->default_value(opt.repeats)->value_name("N")
                      ->notifier(cli::atLeast("--repeats", 1)),
       "timed runs per query and method (the fastest counts)")
      ("rrt-queries", po::value<int>(&opt.rrt_queries)->default_value(opt.rrt_queries)->value_name("N")
                          ->notifier(cli::atLeast("--rrt-queries", 0)),
       "queries also planned with RRT*")
      ("rrt-time", po::value<double>(&opt.rrt_time)->default_value(opt.rrt_time)->value_name("S")
                       ->notifier(cli::atLeast("--rrt-time", 0.0)),
       "RRT* time limit per query [s]")
      ("lambda-len", po::value<double>(&opt.lambda_len)->default_value(opt.lambda_len)->value_name("L")
                         ->notifier(cli::notNan("--lambda-len")),
       "edge cost length weight [1/m]")
      ("lambda-info", po::value<double>(&opt.lambda_info)->default_value(opt.lambda_info)->value_name("I")
                          ->notifier(cli::notNan("--lambda-info")),
       "edge cost acquisition weight [1/m]")
      ("seed", po::value<unsigned>(&opt.seed)->default_value(opt.seed)->value_name("S"), "seed of map and queries");
  return cli::run("ajl_bench_planner", std::cerr, [&] {
    po::variables_map vm;
    if (!cl.parse(cli::arguments(argc, argv), std::cout, vm))
      return cli::kExitOk;
    try
    {
      planning::validateLambdas(opt.lambda_len, opt.lambda_info);
    }
    catch (const std::invalid_argument& e)
    {
      throw cli::UsageError(e.what());
    }
    return run(opt);
  });
}
