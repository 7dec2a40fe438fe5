// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/evaluation.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/eval_scenario.h"
#include "active_jammer_localization/evaluation/iterations_csv.h"
#include "active_jammer_localization/evaluation/parallel_for.h"
#include "active_jammer_localization/evaluation/plots.h"
#include "active_jammer_localization/evaluation/progress_bar.h"
#include "active_jammer_localization/evaluation/report.h"
#include "active_jammer_localization/evaluation/results.h"
#include "active_jammer_localization/evaluation/summary.h"
#include "active_jammer_localization/evaluation/trial_runner.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace fs = std::filesystem;

namespace
{
using Clock = std::chrono::steady_clock;

void writeTimingFile(const std::string& out_dir, const std::vector<IterationRow>& rows, double run_seconds, int jobs)
{
  std::ofstream o(out_dir + "/timing.md");
  if (!o)
    throw std::runtime_error(out_dir + "/timing.md: cannot write");
  writeTiming(o, rows, RunOrder(rows), run_seconds, jobs);
}

void merge(const EvalOptions& options, std::ostream& log)
{
  std::vector<IterationRow> rows;
  for (const std::string& in : options.merge_inputs)
  {
    const std::string path = fs::is_directory(in) ? in + "/iterations.csv" : in;
    const std::vector<IterationRow> part = readIterations(path);
    rows.insert(rows.end(), part.begin(), part.end());
    log << "ajl_eval: merged " << part.size() << " rows from " << path << "\n";
  }
  writeResults(options.out, rows);
  writeTimingFile(options.out, rows, 0.0, options.jobs);
  if (options.plots)
    makePlots(options.out, PlotSearch::fromEnvironment(options.plot_script), log);
}

std::string jammerText(const field::GroundTruth& truth)
{
  if (truth.jammers().empty())
    return "no jammer (jammers: [])";
  std::ostringstream s;
  s << (truth.jammers().size() == 1 ? "jammer at " : "jammers at ");
  for (std::size_t k = 0; k < truth.jammers().size(); ++k)
    s << (k ? ", (" : "(") << truth.jammers()[k].position[0] << ", " << truth.jammers()[k].position[1] << ")";
  return s.str();
}

/** Load every scenario first, so that a bad one fails before any trial runs. Names are made unique. */
std::vector<std::unique_ptr<EvalScenario>> loadScenarios(const EvalOptions& options, std::ostream& log)
{
  std::vector<std::unique_ptr<EvalScenario>> scenarios;
  std::set<std::string> names;
  for (const std::string& dir : options.scenarios)
  {
    std::unique_ptr<EvalScenario> s;
    try
    {
      s = EvalScenario::load(dir, options.params.noise_variance_db2);
    }
    catch (const std::exception& e)
    {
      throw cli::UsageError("cannot load scenario '" + dir + "': " + e.what());
    }
    std::string unique = s->name;
    for (int k = 2; names.count(unique); ++k)
      unique = s->name + "_" + std::to_string(k);
    names.insert(unique);
    s->name = unique;
    log << "ajl_eval: scenario " << unique << ": |F| = " << s->world.feasibleSet().size() << " cells, "
        << jammerText(s->truth);
    if (s->truth.field()->filledCells() > 0)
      log << ", warning: " << s->truth.field()->filledCells() << " NaN field cells in free cells set to the floor";
    log << "\n";
    for (const std::string& w : s->truth.warnings())
      log << "ajl_eval: warning: " << w << "\n";
    scenarios.push_back(std::move(s));
  }
  return scenarios;
}

struct ScenarioTask
{
  int scenario = 0;
  TrialTask trial;
};

/** The trials of this shard: per scenario, per label (method, or method x kappa in a sweep), per trial. */
std::vector<ScenarioTask> shardTasks(const EvalOptions& options, int scenario_count)
{
  std::vector<TrialTask> labels;
  if (!options.kappa_sweep.empty())
  {
    for (double k : options.kappa_sweep)
      for (const std::string& m : options.methods)
        labels.push_back(TrialTask{m, kappaSweepLabel(m, k), k, 0});
  }
  else
    for (const std::string& m : options.methods)
      labels.push_back(TrialTask{m, m, options.params.kappa, 0});
  std::vector<ScenarioTask> tasks;
  for (int s = 0; s < scenario_count; ++s)
    for (const TrialTask& l : labels)
      for (int t = 0; t < options.trials; ++t)
        if (t % options.shard_count == options.shard_index - 1)
        {
          ScenarioTask task{s, l};
          task.trial.trial = t;
          tasks.push_back(task);
        }
  return tasks;
}
}  // namespace

void runEvaluation(const EvalOptions& options, std::ostream& log)
{
  if (!options.merge_inputs.empty())
  {
    merge(options, log);
    return;
  }
  const std::vector<std::unique_ptr<EvalScenario>> scenarios = loadScenarios(options, log);
  const bool sweep = !options.kappa_sweep.empty();
  const int iterations = sweep ? options.at_iteration : options.params.iterations;
  const std::vector<ScenarioTask> tasks = shardTasks(options, static_cast<int>(scenarios.size()));
  if (tasks.empty())
    throw cli::UsageError("--shard " + std::to_string(options.shard_index) + "/" +
                          std::to_string(options.shard_count) + " has no trials (only " +
                          std::to_string(options.trials) + " trials)");
  log << "ajl_eval: " << tasks.size() << " trials x " << iterations << " iterations, profile " << options.profile
      << ", " << options.jobs << " job(s)";
  if (options.sensing.mode != SensingMode::kWaypoints || options.sensing.noise.model != field::NoiseModel::kIid)
    log << ", sensing " << sensingModeName(options.sensing.mode) << ", noise "
        << field::noiseModelName(options.sensing.noise.model);
  if (options.team.robots > 1)
    log << ", " << options.team.robots << " robots " << coordinationName(options.team.coordination);
  if (options.shard_count > 1)
    log << ", shard " << options.shard_index << "/" << options.shard_count;
  log << "\n";

  std::vector<TrialRunner> runners;
  for (const auto& s : scenarios)
    runners.emplace_back(*s, options.params, options.seed, iterations, options.sensing, options.team);
  std::vector<std::vector<IterationRow>> results(tasks.size());
  ProgressBar progress(log, tasks.size(), options.progress, isatty(STDERR_FILENO) != 0);
  const auto start = Clock::now();
  parallelFor(tasks.size(), options.jobs, [&](std::size_t i) {
    const ScenarioTask& t = tasks[i];
    try
    {
      results[i] = runners[static_cast<std::size_t>(t.scenario)].run(t.trial);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("trial failed: scenario " + scenarios[static_cast<std::size_t>(t.scenario)]->name +
                               ", method " + t.trial.label + ", trial " + std::to_string(t.trial.trial) + ": " +
                               e.what());
    }
    progress.advance();
  });
  const double run_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<IterationRow> rows;
  for (const auto& r : results)
    rows.insert(rows.end(), r.begin(), r.end());
  writeResults(options.out, rows);
  writeTimingFile(options.out, rows, run_seconds, options.jobs);
  log << "ajl_eval: wrote " << options.out << "/{iterations.csv,summary.csv,table.md,timing.md} in "
      << formatDuration(run_seconds) << "\n";
  if (options.plots)
    makePlots(options.out, PlotSearch::fromEnvironment(options.plot_script), log);
}

}  // namespace evaluation
}  // namespace active_jammer_localization
