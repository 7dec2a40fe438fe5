// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/trial_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "active_jammer_localization/evaluation/metrics.h"
#include "active_jammer_localization/gp/elapsed.h"
#include "active_jammer_localization/localization/jammer_localizer.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
using Clock = std::chrono::steady_clock;

std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t trialSeed(std::uint64_t run_seed, int trial)
{
  return splitmix64(run_seed ^ splitmix64(static_cast<std::uint64_t>(trial) + 1));
}

std::mt19937 trialStream(std::uint64_t trial_seed, TrialStream stream, int robot)
{
  const unsigned lo = static_cast<unsigned>(trial_seed & 0xffffffffu), hi = static_cast<unsigned>(trial_seed >> 32);
  if (robot == 0)
  {
    std::seed_seq seq{lo, hi, static_cast<unsigned>(stream)};
    return std::mt19937(seq);
  }
  std::seed_seq seq{lo, hi, static_cast<unsigned>(stream), static_cast<unsigned>(robot)};
  return std::mt19937(seq);
}

TrialRunner::TrialRunner(const EvalScenario& scenario, const localization::LocalizerParams& params,
                         std::uint64_t run_seed, int iterations, const Sensing& sensing, const Team& team)
  : scenario_(scenario), params_(params), run_seed_(run_seed), iterations_(iterations), sensing_(sensing), team_(team)
{
  field::ReceiverNoise(sensing_.noise, std::mt19937(), std::mt19937());  // range checks of the noise settings
  if (team_.robots < 1)
    throw std::invalid_argument("TrialRunner: robots must be >= 1, got " + std::to_string(team_.robots));
  const std::size_t cells = scenario_.world.feasibleSet().size();
  if (static_cast<std::size_t>(team_.robots) > cells)
    throw std::invalid_argument("TrialRunner: " + std::to_string(team_.robots) + " robots need distinct start cells, " +
                                "but F has " + std::to_string(cells));
}

std::vector<IterationRow> TrialRunner::run(const TrialTask& task) const
{
  const world::FeasibleSet& F = scenario_.world.feasibleSet();
  const field::MeasurementSimulator& sim = *scenario_.simulator;
  const std::vector<field::Jammer>& jammers = scenario_.truth.jammers();
  const std::uint64_t seed = trialSeed(run_seed_, task.trial);
  std::mt19937 start_rng = trialStream(seed, TrialStream::kStart);
  std::mt19937 d0_rng = trialStream(seed, TrialStream::kD0);
  std::mt19937 noise_rng = trialStream(seed, TrialStream::kNoise);

  const int nF = static_cast<int>(F.size());
  const int robots = team_.robots;
  // Distinct start cells; robot 0's is the lone robot's draw.
  std::vector<int> starts;
  while (static_cast<int>(starts.size()) < robots)
  {
    const int k = std::uniform_int_distribution<int>(0, nF - 1)(start_rng);
    if (std::find(starts.begin(), starts.end(), k) == starts.end())
      starts.push_back(k);
  }
  // D0: distinct cells uniform from F (with replacement only when b0 > |F|).
  const int b0 = params_.initial_readings;
  std::vector<int> d0;
  if (b0 <= nF)
  {
    std::vector<int> idx(nF);
    std::iota(idx.begin(), idx.end(), 0);
    for (int i = 0; i < b0; ++i)
    {
      const int j = std::uniform_int_distribution<int>(i, nF - 1)(d0_rng);
      std::swap(idx[i], idx[j]);
      d0.push_back(idx[i]);
    }
  }
  else
  {
    for (int i = 0; i < b0; ++i)
      d0.push_back(std::uniform_int_distribution<int>(0, nF - 1)(d0_rng));
  }

  localization::LocalizerParams p = params_;
  p.strategy = task.method;
  p.kappa = task.kappa;
  p.iterations = iterations_;
  const field::ReceiverNoiseParams& np = sensing_.noise;
  const bool ar1 = np.model == field::NoiseModel::kAr1;
  if (ar1)  // the localizer's nominal noise is the receiver's marginal one
    p.noise_variance_db2 = np.sigma_db * np.sigma_db;
  else if (sim.params().noise_variance > 0.0)  // the localizer's nominal noise is the simulator's
    p.noise_variance_db2 = sim.params().noise_variance;
  p.seed = static_cast<unsigned>(splitmix64(seed + 7) & 0xffffffffu);
  localization::JammerLocalizer loc(scenario_.world, p, F.cell(static_cast<std::size_t>(starts[0])));
  std::vector<field::ReceiverNoise> receivers;  // one receiver per robot
  for (int k = 0; k < robots; ++k)
  {
    if (k > 0)
      loc.addRobot(F.cell(static_cast<std::size_t>(starts[k])));
    receivers.emplace_back(np, trialStream(seed, TrialStream::kReceiver, k), trialStream(seed, TrialStream::kOutliers, k));
  }

  // A reading at (x, y) with the value of free cell c. D0 (crowdsourced: other receivers; robot < 0) keeps i.i.d.
  // noise; a robot's own receiver gets the noise model (and the outliers).
  auto readAt = [&](double x, double y, const world::Cell& c, int iteration, int robot) {
    const bool agent = robot >= 0;
    world::Reading r;
    if (!ar1)
      r = sim.readCell(c, noise_rng);  // the paper's draw, unchanged
    else
    {
      const double expected = sim.expected(c);
      r.rss_dbm = agent ? expected + receivers[robot].next()
                        : expected + np.sigma_db * std::normal_distribution<double>(0.0, 1.0)(noise_rng);
    }
    if (agent)
      r.rss_dbm = receivers[robot].outlier(r.rss_dbm);
    r.x = x;
    r.y = y;
    // The simulated receiver reports no variance: the localizer takes its nominal noise, the simulator's.
    r.variance = std::numeric_limits<double>::quiet_NaN();
    r.time = iteration;
    loc.addReading(r);
  };
  const world::GridGeometry& g = scenario_.world.geometry();
  auto measure = [&](const world::Cell& c, int iteration, int robot) {
    readAt(g.centerX(c.i), g.centerY(c.j), c, iteration, robot);
  };
  // Path sensing: a reading every reading_spacing_m along the driven polyline of cell centres (the distance since
  // the last reading carries over between iterations), or one per cell step. RIS does not drive.
  const bool path_sensing = sensing_.mode == SensingMode::kPath && task.method != "ris";
  const double spacing = sensing_.reading_spacing_m;
  std::vector<double> since_readings(static_cast<std::size_t>(robots), 0.0);
  auto sensePath = [&](const std::vector<world::Cell>& path, int iteration, int robot) {
    double& since_reading = since_readings[static_cast<std::size_t>(robot)];
    for (std::size_t i = 1; i < path.size(); ++i)
    {
      const world::Cell& a = path[i - 1];
      const world::Cell& b = path[i];
      if (spacing <= 0.0)
      {
        measure(b, iteration, robot);
        continue;
      }
      const double ax = g.centerX(a.i), ay = g.centerY(a.j), bx = g.centerX(b.i), by = g.centerY(b.j);
      const double len = std::hypot(bx - ax, by - ay);
      double at = spacing - since_reading;  // distance along this step of the next reading
      for (; at <= len; at += spacing)
      {
        const double x = ax + (bx - ax) * at / len, y = ay + (by - ay) * at / len;
        world::Cell c = g.cellAt(x, y);
        if (!F.contains(c))  // on a corner between cells: the nearer end of the step
          c = at < 0.5 * len ? a : b;
        readAt(x, y, c, iteration, robot);
      }
      since_reading = len - (at - spacing);
    }
  };

  std::vector<IterationRow> rows;
  rows.reserve(static_cast<std::size_t>(iterations_) + 1);
  double path_m = 0.0, path_max_m = 0.0;
  auto record = [&](int iteration, double wall_ms, int exploit) {
    const localization::Estimates& e = loc.estimates();
    const localization::StageTimes& t = loc.stageTimes();
    IterationRow r;
    r.scenario = scenario_.name;
    r.method = task.label;
    r.trial = task.trial;
    r.iteration = iteration;
    r.n_samples = loc.readings();
    r.sme_m = roundFixed(estimateError(e.sme, jammers), 4);
    r.boe_m = roundFixed(estimateError(e.boe, jammers), 4);
    r.theta_m = roundFixed(estimateError(e.theta, jammers), 4);
    std::vector<Eigen::Vector2d> boe;
    for (const localization::JammerEstimate& j : e.jammers)
      boe.emplace_back(j.boe.x, j.boe.y);
    const SetErrors set = setErrors(jammers, boe);
    r.n_jammers = set.jammers;
    r.n_estimates = set.estimates;
    r.ospa_m = roundFixed(set.ospa_m, 4);
    r.found_3m = static_cast<double>(set.found.size());
    r.found_ids = set.found;
    r.path_m = roundFixed(path_m, 4);
    r.robots = robots;
    r.path_max_m = roundFixed(path_max_m, 4);
    r.wall_ms = roundFixed(wall_ms, 3);
    r.kappa = task.kappa;
    r.region_m = roundFixed(e.region_radius_m, 4);
    r.exploit = exploit;
    r.stop = e.stop ? 1 : 0;
    r.refit_ms = roundFixed(t.refit_ms, 3);
    r.posterior_ms = roundFixed(t.posterior_ms, 3);
    r.acquisition_ms = iteration == 0 ? 0.0 : roundFixed(t.acquisition_ms, 3);
    r.plan_ms = iteration == 0 ? 0.0 : roundFixed(t.plan_ms, 3);
    r.fit_failures = loc.fitFailures();
    rows.push_back(r);
  };

  auto t0 = Clock::now();
  for (int k : d0)
    measure(F.cell(static_cast<std::size_t>(k)), 0, -1);
  loc.update();
  record(0, msSince(t0), 0);
  const bool coordinated = team_.coordination == Coordination::kCoordinated;
  std::vector<localization::StepResult> steps(static_cast<std::size_t>(robots));
  for (int n = 1; n <= iterations_; ++n)
  {
    t0 = Clock::now();
    double longest = 0.0;
    for (int k = 0; k < robots; ++k)
    {
      localization::StepResult& s = steps[static_cast<std::size_t>(k)];
      s = loc.plan(k);
      path_m += s.length_m;
      longest = std::max(longest, s.length_m);
      if (coordinated && k + 1 < robots)  // where this robot will read: the driven cells, or its waypoints
        loc.commit(s.target, path_sensing ? std::vector<world::Cell>(s.path.begin() + (s.path.empty() ? 0 : 1),
                                                                      s.path.end())
                                          : s.waypoints);
    }
    path_max_m += longest;
    for (int k = 0; k < robots; ++k)
    {
      const localization::StepResult& s = steps[static_cast<std::size_t>(k)];
      if (path_sensing)
        sensePath(s.path, n, k);
      else
        for (const world::Cell& c : s.waypoints)
          measure(c, n, k);
    }
    loc.update();
    // exploit column (robot 0): 0 = acquisition target, 1 = exploitation step, 2 = local exploitation step,
    // 3 = search.
    const localization::StepResult& s0 = steps.front();
    record(n, msSince(t0), s0.exploit ? 1 : (s0.local ? 2 : (s0.search ? 3 : 0)));
  }
  return rows;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
