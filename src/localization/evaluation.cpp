// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/evaluation.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/localization/metrics.h"
#include "active_jammer_localization/localization/truth_field.h"
#include "active_jammer_localization/planning/sampling_strategy.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace localization
{
namespace fs = std::filesystem;

namespace
{
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------------------------
// Argument parsing helpers

std::vector<std::string> splitList(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty())
      out.push_back(item);
  return out;
}

double parseDouble(const std::string& flag, const std::string& v)
{
  if (v == "inf" || v == "Inf" || v == "INF")
    return std::numeric_limits<double>::infinity();
  try
  {
    std::size_t pos = 0;
    const double d = std::stod(v, &pos);
    if (pos != v.size() || std::isnan(d))
      throw std::invalid_argument(v);
    return d;
  }
  catch (const std::exception&)
  {
    throw EvalUsageError(flag + ": expected a number, got '" + v + "'");
  }
}

long parseInt(const std::string& flag, const std::string& v)
{
  try
  {
    std::size_t pos = 0;
    const long i = std::stol(v, &pos);
    if (pos != v.size())
      throw std::invalid_argument(v);
    return i;
  }
  catch (const std::exception&)
  {
    throw EvalUsageError(flag + ": expected an integer, got '" + v + "'");
  }
}

bool parseBool(const std::string& flag, const std::string& v)
{
  if (v == "on" || v == "true" || v == "1" || v == "yes")
    return true;
  if (v == "off" || v == "false" || v == "0" || v == "no")
    return false;
  throw EvalUsageError(flag + ": expected on|off, got '" + v + "'");
}

std::string fmt(double v, int decimals = 4)
{
  if (std::isnan(v))
    return "nan";
  if (std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  // Avoid "-0.0000".
  if (std::string(buf).find_first_not_of("-0.") == std::string::npos)
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, 0.0);
  return buf;
}

/** @brief Round through the CSV text form, so merged shards reproduce summaries bit for bit. */
double rounded(double v, int decimals = 4)
{
  if (!std::isfinite(v))
    return v;
  return std::stod(fmt(v, decimals));
}

std::string kappaLabel(double k)
{
  std::ostringstream s;
  s << k;
  return s.str();
}

// ---------------------------------------------------------------------------------------------------------------
// Seeds: the trial seed fixes start cell, D0 and noise for every method of the trial.

std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::mt19937 streamRng(std::uint64_t trial_seed, unsigned stream)
{
  std::seed_seq seq{static_cast<unsigned>(trial_seed & 0xffffffffu), static_cast<unsigned>(trial_seed >> 32), stream};
  return std::mt19937(seq);
}

// ---------------------------------------------------------------------------------------------------------------

struct ScenarioContext
{
  std::string name;
  world::WorldModel world;
  std::unique_ptr<TruthField> truth;
};

struct Task
{
  int scenario = 0;
  std::string method;
  std::string label;
  double kappa = 2.0;
  int trial = 0;
};

std::vector<IterationRow> runTrial(const ScenarioContext& ctx, const Task& task, const EvalOptions& options,
                                   int iterations)
{
  const world::FeasibleSet& F = ctx.world.feasibleSet();
  const world::GridGeometry& g = ctx.world.geometry();
  const TruthField& truth = *ctx.truth;
  const std::uint64_t trial_seed = splitmix64(options.seed ^ splitmix64(static_cast<std::uint64_t>(task.trial) + 1));
  std::mt19937 start_rng = streamRng(trial_seed, 1);
  std::mt19937 d0_rng = streamRng(trial_seed, 2);
  std::mt19937 noise_rng = streamRng(trial_seed, 3);

  const int nF = static_cast<int>(F.size());
  const world::Cell start = F.cell(std::uniform_int_distribution<int>(0, nF - 1)(start_rng));
  // D0: distinct cells uniform from F (with replacement only when b0 > |F|).
  const int b0 = options.params.initial_readings;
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

  LocalizerParams p = options.params;
  p.strategy = task.method;
  p.kappa = task.kappa;
  p.iterations = iterations;
  p.noise_variance_db2 = truth.noiseVariance();
  p.seed = static_cast<unsigned>(splitmix64(trial_seed + 7) & 0xffffffffu);
  JammerLocalizer loc(ctx.world, p, start);

  auto reading = [&](int k) {
    const world::Cell& c = F.cell(static_cast<std::size_t>(k));
    world::Reading r;
    r.x = g.centerX(c.i);
    r.y = g.centerY(c.j);
    r.rss_dbm = truth.sample(k, noise_rng);
    loc.addReading(r);
  };

  std::vector<IterationRow> rows;
  rows.reserve(static_cast<std::size_t>(iterations) + 1);
  double path_m = 0.0;
  // exploit column: 0 = acquisition target, 1 = exploitation step, 2 = local exploitation step.
  auto record = [&](int iteration, double wall_ms, int exploit) {
    const Estimates& e = loc.estimates();
    const StageTimes& t = loc.stageTimes();
    IterationRow r;
    r.scenario = ctx.name;
    r.method = task.label;
    r.trial = task.trial;
    r.iteration = iteration;
    r.n_samples = loc.readings();
    r.sme_m = e.sme.valid ? rounded(cellError(g, e.sme.cell, truth.jammerX(), truth.jammerY())) : kNaN;
    r.boe_m = e.boe.valid ? rounded(cellError(g, e.boe.cell, truth.jammerX(), truth.jammerY())) : kNaN;
    r.theta_m = e.theta.valid ? rounded(std::hypot(e.theta.x - truth.jammerX(), e.theta.y - truth.jammerY())) : kNaN;
    r.path_m = rounded(path_m);
    r.wall_ms = rounded(wall_ms, 3);
    r.kappa = task.kappa;
    r.region_m = rounded(e.region_radius_m);
    r.exploit = exploit;
    r.stop = e.stop ? 1 : 0;
    r.refit_ms = rounded(t.refit_ms, 3);
    r.posterior_ms = rounded(t.posterior_ms, 3);
    r.acquisition_ms = iteration == 0 ? 0.0 : rounded(t.acquisition_ms, 3);
    r.plan_ms = iteration == 0 ? 0.0 : rounded(t.plan_ms, 3);
    rows.push_back(r);
  };

  auto t0 = Clock::now();
  for (int k : d0)
    reading(k);
  loc.update();
  record(0, std::chrono::duration<double, std::milli>(Clock::now() - t0).count(), 0);
  for (int n = 1; n <= iterations; ++n)
  {
    t0 = Clock::now();
    const StepResult s = loc.plan();
    path_m += s.length_m;
    for (const world::Cell& c : s.waypoints)
      reading(F.indexOf(c));
    loc.update();
    record(n, std::chrono::duration<double, std::milli>(Clock::now() - t0).count(),
           s.exploit ? 1 : (s.local ? 2 : 0));
  }
  return rows;
}

std::string formatDuration(double s)
{
  if (!std::isfinite(s) || s < 0)
    return "--";
  const long t = static_cast<long>(std::lround(s));
  std::ostringstream o;
  if (t >= 3600)
    o << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else
    o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

std::string scriptsDir()
{
  // This file lives in <source>/src/localization/; the plot script in <source>/scripts/.
  return (fs::path(__FILE__).parent_path().parent_path().parent_path() / "scripts").string();
}

void runPlots(const std::string& out, std::ostream& log)
{
  const char* env = std::getenv("AJL_PLOT_SCRIPT");
  const std::string script = env ? env : scriptsDir() + "/plot_results.py";
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!fs::exists(script))
  {
    log << "ajl_eval: plots skipped (no " << script << ")\n";
    return;
  }
  if (std::system((python + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
  {
    log << "ajl_eval: plots skipped (" << python << " has no matplotlib)\n";
    return;
  }
  const std::string cmd = python + " '" + script + "' '" + out + "' >/dev/null";
  if (std::system(cmd.c_str()) != 0)
    log << "ajl_eval: warning: plot script failed: " << cmd << "\n";
  else
    log << "ajl_eval: figures written to " << out << "\n";
}

// ---------------------------------------------------------------------------------------------------------------
// Results

const std::vector<std::string>& metricNames()
{
  static const std::vector<std::string> names{"sme_m", "boe_m", "theta_m", "path_m"};
  return names;
}

double metricOf(const IterationRow& r, const std::string& m)
{
  if (m == "sme_m")
    return r.sme_m;
  if (m == "boe_m")
    return r.boe_m;
  if (m == "theta_m")
    return r.theta_m;
  return r.path_m;
}

/** @brief Ranks of scenarios and methods by first appearance (the command's order in an unsharded run). */
struct Ranks
{
  std::vector<std::string> scenarios, methods;
  int scenario(const std::string& s) const
  {
    return static_cast<int>(std::find(scenarios.begin(), scenarios.end(), s) - scenarios.begin());
  }
  int method(const std::string& m) const
  {
    return static_cast<int>(std::find(methods.begin(), methods.end(), m) - methods.begin());
  }
};

Ranks ranksOf(const std::vector<IterationRow>& rows)
{
  Ranks r;
  for (const IterationRow& row : rows)
  {
    if (std::find(r.scenarios.begin(), r.scenarios.end(), row.scenario) == r.scenarios.end())
      r.scenarios.push_back(row.scenario);
    if (std::find(r.methods.begin(), r.methods.end(), row.method) == r.methods.end())
      r.methods.push_back(row.method);
  }
  return r;
}

std::string displayName(const std::string& label)
{
  const std::string base = label.substr(0, label.find('@'));
  const std::string rest = label.size() > base.size() ? " " + label.substr(base.size() + 1) : "";
  if (base == "ris")
    return "RIS" + rest;
  if (base == "rm")
    return "RM" + rest;
  if (base == "aucb_inf")
    return "A-UCB* (δ=∞)" + rest;
  if (base == "aucb")
    return "A-UCB*" + rest;
  return label;
}

using SummaryKey = std::tuple<int, int, int>;  // scenario rank, method rank, iteration

std::map<SummaryKey, std::map<std::string, Quantiles>> summarize(const std::vector<IterationRow>& rows,
                                                                 const Ranks& ranks)
{
  std::map<SummaryKey, std::map<std::string, std::vector<double>>> values;
  for (const IterationRow& r : rows)
  {
    auto& slot = values[SummaryKey{ranks.scenario(r.scenario), ranks.method(r.method), r.iteration}];
    for (const std::string& m : metricNames())
      slot[m].push_back(metricOf(r, m));
  }
  std::map<SummaryKey, std::map<std::string, Quantiles>> out;
  for (const auto& kv : values)
    for (const auto& mv : kv.second)
      out[kv.first][mv.first] = quantiles(mv.second);
  return out;
}

std::string cellText(const Quantiles& q, int decimals = 1)
{
  if (q.count == 0)
    return "–";
  return fmt(q.median, decimals) + " [" + fmt(q.q25, decimals) + "–" + fmt(q.q75, decimals) + "]";
}

void writeTable(std::ostream& o, const std::map<SummaryKey, std::map<std::string, Quantiles>>& summary,
                const Ranks& ranks, int iteration, int trials)
{
  // Paper order: RIS, RM, A-UCB* (inf), A-UCB*, then anything else.
  std::vector<int> order;
  for (const char* m : {"ris", "rm", "aucb_inf", "aucb"})
  {
    const int r = ranks.method(m);
    if (r < static_cast<int>(ranks.methods.size()))
      order.push_back(r);
  }
  for (int r = 0; r < static_cast<int>(ranks.methods.size()); ++r)
    if (std::find(order.begin(), order.end(), r) == order.end())
      order.push_back(r);

  std::vector<bool> has_theta(ranks.scenarios.size(), false);
  for (const auto& kv : summary)
    if (std::get<2>(kv.first) == iteration && kv.second.count("theta_m") && kv.second.at("theta_m").count > 0)
      has_theta[std::get<0>(kv.first)] = true;

  o << "Localisation error [m], median [25%–75%] over " << trials << " trials, iteration " << iteration << "\n\n";
  o << "| Method |";
  for (std::size_t s = 0; s < ranks.scenarios.size(); ++s)
  {
    o << " " << ranks.scenarios[s] << " SME | " << ranks.scenarios[s] << " BOE |";
    if (has_theta[s])
      o << " " << ranks.scenarios[s] << " θ |";
  }
  o << "\n|---|";
  for (std::size_t s = 0; s < ranks.scenarios.size(); ++s)
    o << (has_theta[s] ? "---|---|---|" : "---|---|");
  o << "\n";
  for (int m : order)
  {
    o << "| " << displayName(ranks.methods[m]) << " |";
    for (std::size_t s = 0; s < ranks.scenarios.size(); ++s)
    {
      auto it = summary.find(SummaryKey{static_cast<int>(s), m, iteration});
      static const Quantiles kNone;
      auto get = [&](const char* metric) -> const Quantiles& {
        if (it == summary.end() || !it->second.count(metric))
          return kNone;
        return it->second.at(metric);
      };
      o << " " << cellText(get("sme_m")) << " | " << cellText(get("boe_m")) << " |";
      if (has_theta[s])
        o << " " << cellText(get("theta_m")) << " |";
    }
    o << "\n";
  }
}

void writeTiming(const std::string& path, const std::vector<IterationRow>& rows, const Ranks& ranks,
                 double run_seconds, int jobs)
{
  std::ofstream o(path);
  o << "Wall time per BO iteration (plan + readings + update), median [25%–75%] over trials x iterations >= 1 [ms]\n\n";
  o << "| scenario | method | iteration | refit | posterior | acquisition | plan | iteration 0 (D0 fit) | trial total [s] |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < ranks.scenarios.size(); ++s)
    for (std::size_t m = 0; m < ranks.methods.size(); ++m)
    {
      std::vector<double> wall, refit, post, acq, plan, first;
      std::map<int, double> trial_total;
      for (const IterationRow& r : rows)
      {
        if (r.scenario != ranks.scenarios[s] || r.method != ranks.methods[m])
          continue;
        trial_total[r.trial] += r.wall_ms / 1000.0;
        if (r.iteration == 0)
        {
          first.push_back(r.wall_ms);
          continue;
        }
        wall.push_back(r.wall_ms);
        refit.push_back(r.refit_ms);
        post.push_back(r.posterior_ms);
        acq.push_back(r.acquisition_ms);
        plan.push_back(r.plan_ms);
      }
      if (wall.empty() && first.empty())
        continue;
      std::vector<double> totals;
      for (const auto& kv : trial_total)
        totals.push_back(kv.second);
      o << "| " << ranks.scenarios[s] << " | " << ranks.methods[m] << " | " << cellText(quantiles(wall)) << " | "
        << fmt(quantile(refit, 0.5), 1) << " | " << fmt(quantile(post, 0.5), 1) << " | "
        << fmt(quantile(acq, 0.5), 1) << " | " << fmt(quantile(plan, 0.5), 1) << " | "
        << fmt(quantile(first, 0.5), 1) << " | " << fmt(quantile(totals, 0.5), 2) << " |\n";
    }
  o << "\nStage columns are medians [ms]; refit = hyperparameter optimisation on refit iterations, else the "
       "regressor's O(n^2) update.\n";
  // Where the time goes: each stage's share of the summed stage times, all trials and iterations (D0 fit included).
  o << "\n| scenario | method | refit % | posterior % | acquisition % | plan % | mean per iteration incl. D0 [ms] |\n";
  o << "|---|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < ranks.scenarios.size(); ++s)
    for (std::size_t m = 0; m < ranks.methods.size(); ++m)
    {
      double sum[4] = {0, 0, 0, 0};
      double wall = 0.0;
      long count = 0;
      for (const IterationRow& r : rows)
      {
        if (r.scenario != ranks.scenarios[s] || r.method != ranks.methods[m])
          continue;
        const double v[4] = {r.refit_ms, r.posterior_ms, r.acquisition_ms, r.plan_ms};
        for (int i = 0; i < 4; ++i)
          if (std::isfinite(v[i]))
            sum[i] += v[i];
        if (std::isfinite(r.wall_ms))
          wall += r.wall_ms;
        ++count;
      }
      const double total = sum[0] + sum[1] + sum[2] + sum[3];
      if (count == 0 || total <= 0.0)
        continue;
      o << "| " << ranks.scenarios[s] << " | " << ranks.methods[m] << " | " << fmt(100.0 * sum[0] / total, 1)
        << " | " << fmt(100.0 * sum[1] / total, 1) << " | " << fmt(100.0 * sum[2] / total, 1) << " | "
        << fmt(100.0 * sum[3] / total, 1) << " | " << fmt(wall / static_cast<double>(count), 1) << " |\n";
    }
  if (run_seconds > 0)
    o << "Run wall time: " << fmt(run_seconds, 1) << " s with --jobs " << jobs << ".\n";
}

}  // namespace

// -----------------------------------------------------------------------------------------------------------------

std::string iterationsHeader()
{
  return "scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms,theta_m,kappa,region_m,exploit,stop,"
         "refit_ms,posterior_ms,acquisition_ms,plan_ms";
}

std::string evalUsage()
{
  return R"(usage: ajl_eval --scenario DIR [--scenario DIR ...] --out OUT [options]
       ajl_eval --merge OUT IN1 IN2 ... [--no-plots]

Runs the headless evaluation (no ROS master): trials x iterations of the BO loop per scenario and method, writes
OUT/iterations.csv, summary.csv, table.md, timing.md (+ kappa_sweep.csv, figures).

  --scenario DIR          ajl-scenario/1 directory (repeatable; comma lists allowed)
  --methods LIST          aucb,aucb_inf,rm,ris [all four]
  --trials N              [100]            --iterations N       [80]
  --profile best|paper    [best]           --seed S             [1]
  --kappa K               UCB kappa [2]    --kappa-sweep LIST   e.g. 0.1,0.5,1,2,3,5,10 (runs to --at-iteration)
  --at-iteration N        [30]             --jobs N             threads, 0 = all cores [1]
  --shard i/N             run trials t with t % N == i-1 (1 <= i <= N); merge the shards with --merge
  --no-plots              do not call scripts/plot_results.py     --no-progress   no progress bar
Overrides of the profile (ablation):
  --mean zero|constant|log_distance   --floor-noise on|off      --refit-every K  --refit-growth G  --refit-cold on|off
  --restarts R  --warm-restarts R  --max-fit-iterations N  --warm-max-fit-iterations N
  --exploit on|off        --exploit-radius M      --region-beta B
  --local-every K (0 = off)   --local-radius M   --local-patience K (0 = never give up)
  --b0 N  --bn N  --delta STEPS|inf  --lambda-len X  --lambda-info X  --noise-variance DB2 (<=0: scenario's)
  --acquisition ucb|ei|pi|thompson   --connectivity 4|8
)";
}

EvalOptions parseEvalArgs(const std::vector<std::string>& args)
{
  EvalOptions o;
  std::vector<std::function<void(LocalizerParams&)>> overrides;
  std::optional<double> kappa;
  bool have_trials = false;
  (void)have_trials;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size() || (args[i + 1].rfind("--", 0) == 0 && args[i + 1].size() > 2))
        throw EvalUsageError(a + ": missing value");
      return args[++i];
    };
    if (a == "--help" || a == "-h")
      o.help = true;
    else if (a == "--scenario")
      for (const std::string& s : splitList(value()))
        o.scenarios.push_back(s);
    else if (a == "--methods")
    {
      o.methods = splitList(value());
      const auto known = planning::samplingStrategyNames();
      for (const std::string& m : o.methods)
        if (std::find(known.begin(), known.end(), m) == known.end())
          throw EvalUsageError("--methods: unknown method '" + m + "' (known: aucb, aucb_inf, rm, ris)");
      if (o.methods.empty())
        throw EvalUsageError("--methods: empty list");
    }
    else if (a == "--trials")
    {
      const long t = parseInt(a, value());
      if (t < 1)
        throw EvalUsageError("--trials must be >= 1");
      o.trials = static_cast<int>(t);
    }
    else if (a == "--iterations")
    {
      const long n = parseInt(a, value());
      if (n < 0)
        throw EvalUsageError("--iterations must be >= 0");
      overrides.push_back([n](LocalizerParams& p) { p.iterations = static_cast<int>(n); });
    }
    else if (a == "--profile")
    {
      o.profile = value();
      if (o.profile != "best" && o.profile != "paper")
        throw EvalUsageError("--profile: unknown profile '" + o.profile + "' (known: best, paper)");
    }
    else if (a == "--kappa")
      kappa = parseDouble(a, value());
    else if (a == "--kappa-sweep")
    {
      for (const std::string& k : splitList(value()))
        o.kappa_sweep.push_back(parseDouble(a, k));
      if (o.kappa_sweep.empty())
        throw EvalUsageError("--kappa-sweep: empty list");
    }
    else if (a == "--at-iteration")
    {
      const long n = parseInt(a, value());
      if (n < 0)
        throw EvalUsageError("--at-iteration must be >= 0");
      o.at_iteration = static_cast<int>(n);
    }
    else if (a == "--seed")
    {
      const long s = parseInt(a, value());
      o.seed = static_cast<std::uint64_t>(s);
    }
    else if (a == "--jobs")
    {
      const long j = parseInt(a, value());
      if (j < 0)
        throw EvalUsageError("--jobs must be >= 0");
      o.jobs = j == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : static_cast<int>(j);
    }
    else if (a == "--out")
      o.out = value();
    else if (a == "--shard")
    {
      const std::string v = value();
      const auto slash = v.find('/');
      if (slash == std::string::npos)
        throw EvalUsageError("--shard: expected i/N, got '" + v + "'");
      o.shard_index = static_cast<int>(parseInt(a, v.substr(0, slash)));
      o.shard_count = static_cast<int>(parseInt(a, v.substr(slash + 1)));
      if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
        throw EvalUsageError("--shard: need 1 <= i <= N, got '" + v + "'");
    }
    else if (a == "--merge")
    {
      o.out = value();
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        o.merge_inputs.push_back(args[++i]);
      if (o.merge_inputs.empty())
        throw EvalUsageError("--merge OUT IN1 [IN2 ...]: no input directories");
    }
    else if (a == "--no-plots")
      o.plots = false;
    else if (a == "--no-progress")
      o.progress = false;
    else if (a == "--mean")
    {
      const std::string v = value();
      MeanKind k;
      try
      {
        k = meanKindFromString(v);
      }
      catch (const std::invalid_argument& e)
      {
        throw EvalUsageError(std::string("--mean: ") + e.what());
      }
      overrides.push_back([k](LocalizerParams& p) { p.mean = k; });
    }
    else if (a == "--floor-noise")
    {
      const bool b = parseBool(a, value());
      overrides.push_back([b](LocalizerParams& p) { p.floor_noise = b; });
    }
    else if (a == "--refit-every")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.refit_every = static_cast<int>(k); });
    }
    else if (a == "--refit-growth")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.refit_growth = d; });
    }
    else if (a == "--refit-cold")
    {
      const bool b = parseBool(a, value());
      overrides.push_back([b](LocalizerParams& p) { p.refit_cold = b; });
    }
    else if (a == "--restarts")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.restarts = static_cast<int>(k); });
    }
    else if (a == "--warm-restarts")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.warm_restarts = static_cast<int>(k); });
    }
    else if (a == "--max-fit-iterations")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.max_fit_iterations = static_cast<int>(k); });
    }
    else if (a == "--warm-max-fit-iterations")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.warm_max_fit_iterations = static_cast<int>(k); });
    }
    else if (a == "--exploit")
    {
      const bool b = parseBool(a, value());
      overrides.push_back([b](LocalizerParams& p) { p.exploit = b; });
    }
    else if (a == "--exploit-radius")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.exploit_radius_m = d; });
    }
    else if (a == "--local-every")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.local_every = static_cast<int>(k); });
    }
    else if (a == "--local-patience")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.local_patience = static_cast<int>(k); });
    }
    else if (a == "--local-radius")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.local_radius_m = d; });
    }
    else if (a == "--region-beta")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.region_beta = d; });
    }
    else if (a == "--b0")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.initial_readings = static_cast<int>(k); });
    }
    else if (a == "--bn")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.readings_per_iteration = static_cast<int>(k); });
    }
    else if (a == "--delta")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.budget_steps = d; });
    }
    else if (a == "--lambda-len")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.lambda_len = d; });
    }
    else if (a == "--lambda-info")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.lambda_info = d; });
    }
    else if (a == "--noise-variance")
    {
      const double d = parseDouble(a, value());
      overrides.push_back([d](LocalizerParams& p) { p.noise_variance_db2 = d; });
    }
    else if (a == "--acquisition")
    {
      const std::string v = value();
      if (v != "ucb" && v != "ei" && v != "pi" && v != "thompson")
        throw EvalUsageError("--acquisition: unknown '" + v + "' (known: ucb, ei, pi, thompson)");
      overrides.push_back([v](LocalizerParams& p) { p.acquisition = v; });
    }
    else if (a == "--connectivity")
    {
      const long k = parseInt(a, value());
      overrides.push_back([k](LocalizerParams& p) { p.connectivity = static_cast<int>(k); });
    }
    else
      throw EvalUsageError("unknown argument '" + a + "' (see --help)");
  }
  if (o.help)
    return o;
  o.params = profileByName(o.profile);
  for (const auto& f : overrides)
    f(o.params);
  if (kappa)
    o.params.kappa = *kappa;
  try
  {
    validate(o.params);
  }
  catch (const std::invalid_argument& e)
  {
    throw EvalUsageError(e.what());
  }
  if (o.out.empty())
    throw EvalUsageError("--out OUT is required");
  if (o.merge_inputs.empty() && o.scenarios.empty())
    throw EvalUsageError("--scenario DIR is required");
  return o;
}

std::vector<IterationRow> readIterations(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw EvalUsageError(path + ": cannot read");
  std::string line;
  if (!std::getline(in, line))
    throw EvalUsageError(path + ":1: empty file");
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  const std::vector<std::string> header = [&] {
    std::vector<std::string> h;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      h.push_back(c);
    return h;
  }();
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i)
    col[header[i]] = i;
  for (const char* need : {"scenario", "method", "trial", "iteration", "n_samples", "sme_m", "boe_m", "path_m",
                           "wall_ms"})
    if (!col.count(need))
      throw EvalUsageError(path + ":1: missing column '" + std::string(need) + "'");
  std::vector<IterationRow> rows;
  int lineno = 1;
  while (std::getline(in, line))
  {
    ++lineno;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      f.push_back(c);
    if (f.size() != header.size())
      throw EvalUsageError(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(header.size()) +
                           " columns, got " + std::to_string(f.size()));
    const std::string where = path + ":" + std::to_string(lineno);
    auto num = [&](const char* name, double fallback) {
      if (!col.count(name))
        return fallback;
      const std::string& v = f[col.at(name)];
      if (v == "nan")
        return kNaN;
      return parseDouble(where + " column " + name, v);
    };
    IterationRow r;
    r.scenario = f[col["scenario"]];
    r.method = f[col["method"]];
    r.trial = static_cast<int>(num("trial", 0));
    r.iteration = static_cast<int>(num("iteration", 0));
    r.n_samples = static_cast<long>(num("n_samples", 0));
    r.sme_m = num("sme_m", kNaN);
    r.boe_m = num("boe_m", kNaN);
    r.path_m = num("path_m", kNaN);
    r.wall_ms = num("wall_ms", kNaN);
    r.theta_m = num("theta_m", kNaN);
    r.kappa = num("kappa", kNaN);
    r.region_m = num("region_m", kNaN);
    r.exploit = static_cast<int>(num("exploit", 0));
    r.stop = static_cast<int>(num("stop", 0));
    r.refit_ms = num("refit_ms", kNaN);
    r.posterior_ms = num("posterior_ms", kNaN);
    r.acquisition_ms = num("acquisition_ms", kNaN);
    r.plan_ms = num("plan_ms", kNaN);
    rows.push_back(std::move(r));
  }
  return rows;
}

void writeResults(const std::string& out_dir, const std::vector<IterationRow>& rows_in, int at_iteration)
{
  (void)at_iteration;
  fs::create_directories(out_dir);
  const Ranks ranks = ranksOf(rows_in);
  std::vector<IterationRow> rows = rows_in;
  std::stable_sort(rows.begin(), rows.end(), [&](const IterationRow& a, const IterationRow& b) {
    const auto ka = std::make_tuple(ranks.scenario(a.scenario), ranks.method(a.method), a.trial, a.iteration);
    const auto kb = std::make_tuple(ranks.scenario(b.scenario), ranks.method(b.method), b.trial, b.iteration);
    return ka < kb;
  });
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].scenario == rows[i - 1].scenario && rows[i].method == rows[i - 1].method &&
        rows[i].trial == rows[i - 1].trial && rows[i].iteration == rows[i - 1].iteration)
      throw EvalUsageError("duplicate row for scenario " + rows[i].scenario + ", method " + rows[i].method +
                           ", trial " + std::to_string(rows[i].trial) + ", iteration " +
                           std::to_string(rows[i].iteration) + " (the same shard merged twice?)");
  {
    std::ofstream o(out_dir + "/iterations.csv");
    if (!o)
      throw std::runtime_error(out_dir + "/iterations.csv: cannot write");
    o << iterationsHeader() << "\n";
    for (const IterationRow& r : rows)
      o << r.scenario << ',' << r.method << ',' << r.trial << ',' << r.iteration << ',' << r.n_samples << ','
        << fmt(r.sme_m) << ',' << fmt(r.boe_m) << ',' << fmt(r.path_m) << ',' << fmt(r.wall_ms, 3) << ','
        << fmt(r.theta_m) << ',' << kappaLabel(r.kappa) << ',' << fmt(r.region_m) << ',' << r.exploit << ','
        << r.stop << ',' << fmt(r.refit_ms, 3) << ',' << fmt(r.posterior_ms, 3) << ','
        << fmt(r.acquisition_ms, 3) << ',' << fmt(r.plan_ms, 3) << "\n";
  }
  const auto summary = summarize(rows, ranks);
  {
    std::ofstream o(out_dir + "/summary.csv");
    o << "scenario,method,iteration,metric,median,q25,q75\n";
    for (const auto& kv : summary)
      for (const std::string& m : metricNames())
      {
        auto it = kv.second.find(m);
        if (it == kv.second.end() || it->second.count == 0)
          continue;
        o << ranks.scenarios[std::get<0>(kv.first)] << ',' << ranks.methods[std::get<1>(kv.first)] << ','
          << std::get<2>(kv.first) << ',' << m << ',' << fmt(it->second.median) << ',' << fmt(it->second.q25) << ','
          << fmt(it->second.q75) << "\n";
      }
  }
  int last = 0;
  std::set<int> trials;
  for (const IterationRow& r : rows)
  {
    last = std::max(last, r.iteration);
    trials.insert(r.trial);
  }
  {
    std::ofstream o(out_dir + "/table.md");
    writeTable(o, summary, ranks, last, static_cast<int>(trials.size()));
    if (last > 30)
    {
      o << "\n";
      writeTable(o, summary, ranks, 30, static_cast<int>(trials.size()));
    }
  }
  // Kappa sweep: labels method@kappa=K, at their last iteration.
  bool sweep = false;
  for (const std::string& m : ranks.methods)
    sweep = sweep || m.find("@kappa=") != std::string::npos;
  if (sweep)
  {
    std::ofstream o(out_dir + "/kappa_sweep.csv");
    o << "scenario,method,kappa,iteration,metric,median,q25,q75\n";
    for (const auto& kv : summary)
    {
      const std::string& label = ranks.methods[std::get<1>(kv.first)];
      const auto at = label.find("@kappa=");
      if (at == std::string::npos || std::get<2>(kv.first) != last)
        continue;
      for (const char* m : {"sme_m", "boe_m", "theta_m"})
      {
        auto it = kv.second.find(m);
        if (it == kv.second.end() || it->second.count == 0)
          continue;
        o << ranks.scenarios[std::get<0>(kv.first)] << ',' << label.substr(0, at) << ',' << label.substr(at + 7)
          << ',' << last << ',' << m << ',' << fmt(it->second.median) << ',' << fmt(it->second.q25) << ','
          << fmt(it->second.q75) << "\n";
      }
    }
  }
}

void runEvaluation(const EvalOptions& options, std::ostream& log)
{
  if (!options.merge_inputs.empty())
  {
    std::vector<IterationRow> rows;
    for (const std::string& in : options.merge_inputs)
    {
      const std::string path = fs::is_directory(in) ? in + "/iterations.csv" : in;
      const auto part = readIterations(path);
      rows.insert(rows.end(), part.begin(), part.end());
      log << "ajl_eval: merged " << part.size() << " rows from " << path << "\n";
    }
    writeResults(options.out, rows, options.at_iteration);
    writeTiming(options.out + "/timing.md", rows, ranksOf(rows), 0.0, options.jobs);
    if (options.plots)
      runPlots(options.out, log);
    return;
  }

  // Load every scenario first: a bad one fails before any trial runs.
  std::vector<std::unique_ptr<ScenarioContext>> scenarios;
  std::set<std::string> names;
  for (const std::string& dir : options.scenarios)
  {
    auto ctx = std::make_unique<ScenarioContext>();
    try
    {
      world::WorldParams wp;
      wp.build_octree = false;
      ctx->world = world::WorldModel::load(dir, wp);
      ctx->truth = std::make_unique<TruthField>(ctx->world, options.params.noise_variance_db2.value_or(0.0));
    }
    catch (const std::exception& e)
    {
      throw EvalUsageError("cannot load scenario '" + dir + "': " + e.what());
    }
    std::string name = ctx->world.scenario().name;
    if (name.empty())
      name = fs::path(dir).filename().string();
    std::replace(name.begin(), name.end(), ',', '_');
    std::string unique = name;
    for (int k = 2; names.count(unique); ++k)
      unique = name + "_" + std::to_string(k);
    names.insert(unique);
    ctx->name = unique;
    log << "ajl_eval: scenario " << unique << ": |F| = " << ctx->world.feasibleSet().size() << " cells, jammer at ("
        << ctx->truth->jammerX() << ", " << ctx->truth->jammerY() << ")";
    if (ctx->truth->nanCellsInF() > 0)
      log << ", warning: " << ctx->truth->nanCellsInF() << " NaN field cells in F set to the floor";
    log << "\n";
    scenarios.push_back(std::move(ctx));
  }

  const bool sweep = !options.kappa_sweep.empty();
  const int iterations = sweep ? options.at_iteration : options.params.iterations;
  std::vector<Task> tasks;
  for (int s = 0; s < static_cast<int>(scenarios.size()); ++s)
  {
    std::vector<std::pair<std::string, double>> labels;
    if (sweep)
    {
      for (double k : options.kappa_sweep)
        for (const std::string& m : options.methods)
          labels.emplace_back(m + "@kappa=" + kappaLabel(k), k);
    }
    else
      for (const std::string& m : options.methods)
        labels.emplace_back(m, options.params.kappa);
    for (const auto& l : labels)
      for (int t = 0; t < options.trials; ++t)
        if (t % options.shard_count == options.shard_index - 1)
        {
          Task task;
          task.scenario = s;
          task.label = l.first;
          task.method = l.first.substr(0, l.first.find('@'));
          task.kappa = l.second;
          task.trial = t;
          tasks.push_back(task);
        }
  }
  if (tasks.empty())
    throw EvalUsageError("--shard " + std::to_string(options.shard_index) + "/" +
                         std::to_string(options.shard_count) + " has no trials (only " +
                         std::to_string(options.trials) + " trials)");
  log << "ajl_eval: " << tasks.size() << " trials x " << iterations << " iterations, profile " << options.profile
      << ", " << options.jobs << " job(s)";
  if (options.shard_count > 1)
    log << ", shard " << options.shard_index << "/" << options.shard_count;
  log << "\n";

  std::vector<std::vector<IterationRow>> results(tasks.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::string error;
  const auto start = Clock::now();
  auto last_print = start - std::chrono::seconds(10);
  const bool tty = isatty(2) != 0;
  auto progress = [&](bool final_line) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::size_t d = done.load();
    const double eta = d > 0 ? elapsed / static_cast<double>(d) * static_cast<double>(tasks.size() - d) : kNaN;
    const int width = 30;
    const int fill = static_cast<int>(width * d / tasks.size());
    log << (tty ? "\r" : "") << "[" << std::string(fill, '=') << std::string(width - fill, ' ') << "] " << d << "/"
        << tasks.size() << " trials, " << formatDuration(elapsed) << " elapsed, ETA " << formatDuration(eta)
        << (tty && !final_line ? "" : "\n") << std::flush;
  };
  auto worker = [&]() {
    for (;;)
    {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size() || failed.load())
        return;
      try
      {
        results[i] = runTrial(*scenarios[tasks[i].scenario], tasks[i], options, iterations);
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failed.exchange(true))
          error = "scenario " + scenarios[tasks[i].scenario]->name + ", method " + tasks[i].label + ", trial " +
                  std::to_string(tasks[i].trial) + ": " + e.what();
        return;
      }
      ++done;
      if (options.progress)
      {
        std::lock_guard<std::mutex> lock(mutex);
        const auto now = Clock::now();
        const double since = std::chrono::duration<double>(now - last_print).count();
        if (since >= (tty ? 0.5 : 10.0) || done.load() == tasks.size())
        {
          last_print = now;
          progress(done.load() == tasks.size());
        }
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(tasks.size())));
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  if (failed)
    throw std::runtime_error("trial failed: " + error);
  const double run_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<IterationRow> rows;
  for (const auto& r : results)
    rows.insert(rows.end(), r.begin(), r.end());
  writeResults(options.out, rows, options.at_iteration);
  writeTiming(options.out + "/timing.md", rows, ranksOf(rows), run_seconds, options.jobs);
  log << "ajl_eval: wrote " << options.out << "/{iterations.csv,summary.csv,table.md,timing.md} in "
      << formatDuration(run_seconds) << "\n";
  if (options.plots)
    runPlots(options.out, log);
}

int evalMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  try
  {
    const EvalOptions o = parseEvalArgs(args);
    if (o.help)
    {
      out << evalUsage();
      return 0;
    }
    runEvaluation(o, err);
    return 0;
  }
  catch (const EvalUsageError& e)
  {
    err << "ajl_eval: error: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    err << "ajl_eval: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace localization
}  // namespace active_jammer_localization
