// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/eval_command_line.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/evaluation.h"
#include "active_jammer_localization/planning/sampling_strategy.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace po = boost::program_options;

namespace
{
const char* const kSynopsis =
    "ajl_eval --scenario DIR [--scenario DIR ...] --out OUT [options]\n"
    "       ajl_eval --merge OUT IN1 IN2 ... [--no-plots]";
const char* const kAbout =
    "Runs the headless evaluation (no ROS master): trials x iterations of the BO loop per scenario and method, and\n"
    "writes OUT/iterations.csv, summary.csv, table.md, timing.md (+ kappa_sweep.csv, figures). Exit code 2 on a bad\n"
    "command line or an unreadable input, 1 on another failure.";

void checkMethods(const std::string& list)
{
  const std::vector<std::string> methods = cli::splitList(list);
  if (methods.empty())
    throw cli::UsageError("--methods: empty list");
  const auto check = cli::oneOf("--methods", planning::samplingStrategyNames());
  for (const std::string& m : methods)
    check(m);
}

std::string valueText(bool v)
{
  return v ? "on" : "off";
}
std::string valueText(localization::MeanKind v)
{
  return localization::meanKindName(v);
}
template <typename T>
std::string valueText(const T& v)
{
  return cli::valueText(v);
}
template <typename T>
std::string valueText(const std::optional<T>& v)
{
  return v ? valueText(*v) : std::string("the scenario's");
}

/** "<what> (best X, paper Y)": an override's description with its value in both profiles. */
template <typename Field>  // a pointer to a LocalizerParams member (some are gp::RefitParams', its base)
std::string described(const std::string& what, Field field)
{
  static const localization::LocalizerParams best = localization::bestProfile();
  static const localization::LocalizerParams paper = localization::paperProfile();
  return what + " (best " + valueText(best.*field) + ", paper " + valueText(paper.*field) + ")";
}

std::string joined(const std::vector<std::string>& items)
{
  std::string s;
  for (const std::string& i : items)
    s += (s.empty() ? "" : ",") + i;
  return s;
}

cli::CommandLine commandLine()
{
  const EvalOptions defaults;
  cli::CommandLine cl(kSynopsis, kAbout);
  cl.options().add_options()
      ("scenario", po::value<std::vector<std::string>>()->composing()->value_name("DIR"),
       "ajl-scenario/1 directory or scenario.yaml (repeatable; comma lists allowed)")
      ("methods", po::value<std::string>()->default_value(joined(defaults.methods))->value_name("LIST")
                      ->notifier(checkMethods),
       "comma list of aucb, aucb_inf, rm, ris")
      ("trials", po::value<int>()->default_value(defaults.trials)->value_name("N")->notifier(cli::atLeast("--trials", 1)),
       "trials per scenario and method")
      ("profile", po::value<std::string>()->default_value(defaults.profile)->value_name("best|paper")
                      ->notifier(cli::oneOf("--profile", {"best", "paper"})),
       "settings: ours (best) or the paper's exact configuration")
      ("seed", po::value<std::uint64_t>()->default_value(defaults.seed)->value_name("S"),
       "run seed; trial t's seed (start cell, D0, noise) is a hash of (S, t)")
      ("kappa-sweep", po::value<std::string>()->value_name("LIST"),
       "one run per kappa, e.g. 0.1,0.5,1,2,3,5,10, each stopped at --at-iteration")
      ("at-iteration", po::value<int>()->default_value(defaults.at_iteration)->value_name("N")
                           ->notifier(cli::atLeast("--at-iteration", 0)),
       "last iteration of a kappa sweep")
      ("jobs", po::value<int>()->default_value(defaults.jobs)->value_name("N")->notifier(cli::atLeast("--jobs", 0)),
       "threads; 0 = all cores (results do not depend on it)")
      ("shard", po::value<std::string>()->value_name("i/N"),
       "run the trials t with t % N == i-1 (1 <= i <= N); merge the shards with --merge");

  cl.group("Output").add_options()
      ("out", po::value<std::string>()->value_name("OUT"), "result directory (required unless --merge)")
      ("merge", po::value<std::vector<std::string>>()->multitoken()->value_name("OUT IN..."),
       "merge the result directories IN... into OUT (no trials run)")
      ("no-plots", po::bool_switch(), "do not run plot_results.py")
      ("no-progress", po::bool_switch(), "no progress bar on stderr")
      ("plot-script", po::value<std::string>()->value_name("FILE"),
       "plot_results.py to run (default: $AJL_PLOT_SCRIPT, else the package's share/.../scripts/ in "
       "CMAKE_PREFIX_PATH, ROS_PACKAGE_PATH or this program's prefix)");

  using LP = localization::LocalizerParams;
  cl.group("Overrides of the profile (ablation; default: the profile's value)").add_options()
      ("iterations", po::value<int>()->value_name("N")->notifier(cli::atLeast("--iterations", 0)),
       described("BO iterations per trial", &LP::iterations).c_str())
      ("kappa", po::value<double>()->value_name("K")->notifier(cli::atLeast("--kappa", 0.0)),
       described("UCB kappa", &LP::kappa).c_str())
      ("mean", po::value<std::string>()->value_name("zero|constant|log_distance")
                   ->notifier(cli::oneOf("--mean", {"zero", "constant", "log_distance"})),
       described("GP prior mean", &LP::mean).c_str())
      ("floor-noise", po::value<cli::OnOff>()->value_name("on|off"),
       described("larger noise for readings at the floor", &LP::floor_noise).c_str())
      ("refit-every", po::value<int>()->value_name("K")->notifier(cli::atLeast("--refit-every", 1)),
       described("refit the hyperparameters at least every K-th update", &LP::refit_every).c_str())
      ("refit-growth", po::value<double>()->value_name("G")->notifier(cli::atLeast("--refit-growth", 0.0)),
       described("also refit when the data grew by this fraction (0 = off)", &LP::refit_growth).c_str())
      ("refit-cold", po::value<cli::OnOff>()->value_name("on|off"),
       described("refits start from the initial hyperparameters", &LP::refit_cold).c_str())
      ("restarts", po::value<int>()->value_name("R")->notifier(cli::atLeast("--restarts", 0)),
       described("random restarts of a cold fit", &LP::restarts).c_str())
      ("warm-restarts", po::value<int>()->value_name("R")->notifier(cli::atLeast("--warm-restarts", 0)),
       described("random restarts of a warm refit", &LP::warm_restarts).c_str())
      ("max-fit-iterations", po::value<int>()->value_name("N")->notifier(cli::atLeast("--max-fit-iterations", 1)),
       described("L-BFGS-B iterations per start of a cold fit", &LP::max_fit_iterations).c_str())
      ("warm-max-fit-iterations", po::value<int>()->value_name("N")
                                      ->notifier(cli::atLeast("--warm-max-fit-iterations", 1)),
       described("L-BFGS-B iterations per start of a warm refit", &LP::warm_max_fit_iterations).c_str())
      ("exploit", po::value<cli::OnOff>()->value_name("on|off"), described("exploitation step", &LP::exploit).c_str())
      ("exploit-radius", po::value<double>()->value_name("M")->notifier(cli::atLeast("--exploit-radius", 0.0)),
       described("exploitation disc radius [m]", &LP::exploit_radius_m).c_str())
      ("region-beta", po::value<double>()->value_name("B")->notifier(cli::atLeast("--region-beta", 0.0)),
       described("credible region beta", &LP::region_beta).c_str())
      ("local-every", po::value<int>()->value_name("K")->notifier(cli::atLeast("--local-every", 0)),
       described("local exploitation every K-th plan (0 = off)", &LP::local_every).c_str())
      ("local-radius", po::value<double>()->value_name("M")->notifier(cli::atLeast("--local-radius", 0.0)),
       described("local exploitation radius [m]", &LP::local_radius_m).c_str())
      ("local-patience", po::value<int>()->value_name("K")->notifier(cli::atLeast("--local-patience", 0)),
       described("give a peak up after K local steps without a new best reading (0 = never)", &LP::local_patience).c_str())
      ("b0", po::value<int>()->value_name("N")->notifier(cli::atLeast("--b0", 0)),
       described("crowdsourced readings in D0", &LP::initial_readings).c_str())
      ("bn", po::value<int>()->value_name("N")->notifier(cli::atLeast("--bn", 1)),
       described("readings per iteration", &LP::readings_per_iteration).c_str())
      ("delta", po::value<double>()->value_name("STEPS|inf")->notifier(cli::atLeast("--delta", 1.0)),
       described("A-UCB* budget per iteration [grid steps]", &LP::budget_steps).c_str())
      ("lambda-len", po::value<double>()->value_name("X")->notifier(cli::notNan("--lambda-len")),
       described("edge cost length weight [1/m] (> lambda-info)", &LP::lambda_len).c_str())
      ("lambda-info", po::value<double>()->value_name("X")->notifier(cli::atLeast("--lambda-info", 0.0)),
       described("edge cost acquisition weight [1/m]", &LP::lambda_info).c_str())
      ("noise-variance", po::value<double>()->value_name("DB2")->notifier([](const double& v) {
         if (!(std::isfinite(v) && v > 0.0))
           throw cli::UsageError("--noise-variance must be finite and > 0 (got " + cli::valueText(v) +
                                 "); leave it out for the scenario's");
       }),
       described("simulated and nominal noise variance [dB^2], > 0; absent = the scenario's", &LP::noise_variance_db2).c_str())
      ("acquisition", po::value<std::string>()->value_name("ucb|ei|pi|thompson")
                          ->notifier(cli::oneOf("--acquisition", {"ucb", "ei", "pi", "thompson"})),
       described("acquisition function", &LP::acquisition).c_str())
      ("connectivity", po::value<int>()->value_name("4|8")->notifier([](const int& c) {
         if (c != 4 && c != 8)
           throw cli::UsageError("--connectivity must be 4 or 8 (got " + std::to_string(c) + ")");
       }),
       described("grid connectivity of the paths", &LP::connectivity).c_str())
      ("exact-max-readings", po::value<int>()->value_name("N")->notifier(cli::atLeast("--exact-max-readings", 0)),
       described("model bound: the exact GP up to N readings, then readings merged per cell", &LP::exact_max_readings)
           .c_str())
      ("inducing-max", po::value<int>()->value_name("N")->notifier(cli::atLeast("--inducing-max", 1)),
       described("model bound: at most N centre (inducing) cells of the merged model", &LP::inducing_max).c_str())
      ("lml-max-cells", po::value<int>()->value_name("N")->notifier(cli::atLeast("--lml-max-cells", 1)),
       described("refit bound: at most N rows in a refit's LML", &LP::lml_max_cells).c_str())
      ("outlier-gate", po::value<double>()->value_name("SD")->notifier(cli::atLeast("--outlier-gate", 0.0)),
       described("down-weight readings this many predictive sd off (0 = off: Gaussian)", &LP::outlier_gate).c_str())
      ("outlier-gate-db", po::value<double>()->value_name("DB")->notifier(cli::atLeast("--outlier-gate-db", 0.0)),
       described("... and this many dB off the posterior mean", &LP::outlier_gate_db).c_str())
      ("outlier-dof", po::value<double>()->value_name("NU")->notifier([](const double& v) {
         if (!(std::isfinite(v) && v > 0.0))
           throw cli::UsageError("--outlier-dof must be finite and > 0 (got " + cli::valueText(v) + ")");
       }),
       described("Student-t degrees of freedom of the gate's weight", &LP::outlier_dof).c_str())
      ("max-jammers", po::value<int>()->value_name("K")->notifier(cli::atLeast("--max-jammers", 1)),
       described("most jammer estimates reported per update", &LP::max_jammers).c_str())
      ("peak-prominence", po::value<double>()->value_name("DB")->notifier(cli::atLeast("--peak-prominence", 0.0)),
       described("a mean peak this far over its saddle is a separate candidate [dB]", &LP::peak_prominence_db).c_str())
      ("peak-floor-margin", po::value<double>()->value_name("DB")->notifier(cli::atLeast("--peak-floor-margin", 0.0)),
       described("a jammer's best reading lies this far above the floor [dB]", &LP::peak_floor_margin_db).c_str())
      ("lobe-margin", po::value<double>()->value_name("DB")->notifier(cli::notNan("--lobe-margin")),
       described("a weaker peak is a lobe unless this far above a stronger one's free-space envelope [dB]",
                 &LP::lobe_margin_db).c_str())
      ("lobe-ref-distance", po::value<double>()->value_name("M")->notifier([](const double& v) {
         if (!(std::isfinite(v) && v > 0.0))
           throw cli::UsageError("--lobe-ref-distance must be finite and > 0 metres (got " + cli::valueText(v) + ")");
       }),
       described("reference distance of the free-space envelope [m]", &LP::lobe_ref_distance_m).c_str())
      ("search-jammers", po::value<cli::OnOff>()->value_name("on|off"),
       described("keep searching for further jammers once the first is measured out", &LP::search_jammers).c_str())
      ("search-evidence", po::value<double>()->value_name("DB")->notifier([](const double& v) {
         if (!std::isfinite(v))
           throw cli::UsageError("--search-evidence must be finite dB (got " + cli::valueText(v) + ")");
       }),
       described("the search goes first where the mean comes within this far of the floor and lobe tests [dB]",
                 &LP::search_evidence_db).c_str())
      ("search-evidence-patience", po::value<int>()->value_name("K")->notifier(cli::atLeast("--search-evidence-patience", 0)),
       described("give that preference up after K such plans without a new best reading or estimate (0 = never)",
                 &LP::search_evidence_patience).c_str())
      ("search-scan-gain", po::value<double>()->value_name("G")->notifier([](const double& v) {
         if (!(std::isfinite(v) && v >= 0.0))
           throw cli::UsageError("--search-scan-gain must be finite and >= 0 (got " + cli::valueText(v) + ")");
       }),
       described("first to where one more jammer explains the readings' excess by G noise variances (0 = off)",
                 &LP::search_scan_gain).c_str());

  const Sensing sensing;
  cl.group("Sensing and receiver noise").add_options()
      ("sensing", po::value<std::string>()->default_value(sensingModeName(sensing.mode))->value_name("waypoints|path")
                      ->notifier(cli::oneOf("--sensing", {"waypoints", "path"})),
       "waypoints: b_n readings per iteration at the waypoints (the paper); path: a reading every --reading-spacing "
       "along the whole driven path (RIS: b_n at its cells)")
      ("reading-spacing", po::value<double>()->value_name("M")->notifier([](const double& v) {
         if (!(std::isfinite(v) && v > 0.0))
           throw cli::UsageError("--reading-spacing must be finite and > 0 metres (got " + cli::valueText(v) + ")");
       }),
       "path sensing: metres between readings (default: one per cell step)")
      ("noise-model", po::value<std::string>()->default_value(field::noiseModelName(sensing.noise.model))
                          ->value_name("iid|ar1")->notifier(cli::oneOf("--noise-model", {"iid", "ar1"})),
       "the agent's receiver noise: iid N(0, sigma^2) of the scenario (the paper), or ar1: AR(1) along its readings "
       "plus a per-trial offset (D0 stays iid with --noise-sigma)")
      ("noise-sigma", po::value<double>()->default_value(sensing.noise.sigma_db)->value_name("DB")
                          ->notifier(cli::atLeast("--noise-sigma", 0.0)),
       "ar1: marginal sd of the noise [dB]")
      ("noise-rho", po::value<double>()->default_value(sensing.noise.rho)->value_name("R")->notifier([](const double& v) {
         if (!(v > -1.0 && v < 1.0))
           throw cli::UsageError("--noise-rho must be in (-1, 1) (got " + cli::valueText(v) + ")");
       }),
       "ar1: correlation of consecutive readings' noise")
      ("receiver-offset", po::value<double>()->default_value(sensing.noise.offset_sd_db)->value_name("DB")
                              ->notifier(cli::atLeast("--receiver-offset", 0.0)),
       "ar1: sd of the per-trial receiver offset [dB]")
      ("outlier-rate", po::value<double>()->default_value(sensing.noise.outlier_rate)->value_name("P")
                           ->notifier(cli::inRange("--outlier-rate", 0.0, 1.0)),
       "fraction of the agent's readings replaced by outliers (+60 dB spikes / -200 dBm, half each)");

  const Team team;
  cl.group("Teams").add_options()
      ("robots", po::value<int>()->default_value(team.robots)->value_name("N")->notifier(cli::atLeast("--robots", 1)),
       "robots sharing the model: distinct start cells from the seed, one plan and its readings each per iteration")
      ("coordination", po::value<std::string>()->default_value(coordinationName(team.coordination))
                           ->value_name("coordinated|independent")
                           ->notifier(cli::oneOf("--coordination", {"coordinated", "independent"})),
       "coordinated: each robot plans around what the robots before it committed to (hallucinated readings, no "
       "shared target); independent: each plans alone on the shared model")
      ("team-hallucinations", po::value<int>()->value_name("K")->notifier(cli::atLeast("--team-hallucinations", 1)),
       described("hallucinated readings per committed robot (its reading cells, evenly spread)",
                 &LP::team_hallucinations).c_str());

  return cl;
}

template <typename T>
void override(const po::variables_map& vm, const char* name, T& target)
{
  if (vm.count(name))
    target = vm[name].as<T>();
}

template <typename T>
void override(const po::variables_map& vm, const char* name, std::optional<T>& target)
{
  if (vm.count(name))
    target = vm[name].as<T>();
}

void overrideSwitch(const po::variables_map& vm, const char* name, bool& target)
{
  if (vm.count(name))
    target = vm[name].as<cli::OnOff>().value;
}

void parseShard(const std::string& v, EvalOptions& o)
{
  const auto slash = v.find('/');
  if (slash == std::string::npos)
    throw cli::UsageError("--shard: expected i/N, got '" + v + "'");
  try
  {
    std::size_t a = 0, b = 0;
    const std::string i = v.substr(0, slash), n = v.substr(slash + 1);
    o.shard_index = std::stoi(i, &a);
    o.shard_count = std::stoi(n, &b);
    if (a != i.size() || b != n.size())
      throw std::invalid_argument(v);
  }
  catch (const std::exception&)
  {
    throw cli::UsageError("--shard: expected i/N with integers, got '" + v + "'");
  }
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw cli::UsageError("--shard: need 1 <= i <= N, got '" + v + "'");
}
}  // namespace

std::string evalHelp()
{
  return commandLine().help();
}

EvalOptions parseEvalArgs(const std::vector<std::string>& args)
{
  po::variables_map vm;
  std::ostringstream help;  // evalMain prints it
  EvalOptions o;
  if (!commandLine().parse(args, help, vm))
  {
    o.help = true;
    return o;
  }
  if (vm.count("scenario"))
    o.scenarios = cli::splitLists(vm["scenario"].as<std::vector<std::string>>());
  o.methods = cli::splitList(vm["methods"].as<std::string>());
  o.trials = vm["trials"].as<int>();
  o.profile = vm["profile"].as<std::string>();
  o.seed = vm["seed"].as<std::uint64_t>();
  o.at_iteration = vm["at-iteration"].as<int>();
  const int jobs = vm["jobs"].as<int>();
  o.jobs = jobs == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : jobs;
  if (vm.count("kappa-sweep"))
  {
    o.kappa_sweep = cli::parseNumberList("--kappa-sweep", vm["kappa-sweep"].as<std::string>());
    for (double k : o.kappa_sweep)
      if (!std::isfinite(k) || k < 0.0)
        throw cli::UsageError("--kappa-sweep: each kappa must be finite and >= 0, got " + cli::valueText(k));
  }
  if (vm.count("shard"))
    parseShard(vm["shard"].as<std::string>(), o);
  override(vm, "out", o.out);
  if (vm.count("merge"))
  {
    const auto& m = vm["merge"].as<std::vector<std::string>>();
    if (m.size() < 2)
      throw cli::UsageError("--merge OUT IN1 [IN2 ...]: no input directories");
    if (vm.count("out"))
      throw cli::UsageError("--merge OUT IN...: OUT is --merge's first value; drop --out");
    o.out = m.front();
    o.merge_inputs.assign(m.begin() + 1, m.end());
  }
  o.plots = !vm["no-plots"].as<bool>();
  o.progress = !vm["no-progress"].as<bool>();
  override(vm, "plot-script", o.plot_script);
  std::error_code ec;
  if (!o.plot_script.empty() && !std::filesystem::is_regular_file(o.plot_script, ec))
    throw cli::UsageError("--plot-script: no file '" + o.plot_script + "'");

  localization::LocalizerParams& p = o.params;
  p = localization::profileByName(o.profile);
  override(vm, "iterations", p.iterations);
  override(vm, "kappa", p.kappa);
  if (vm.count("mean"))
    p.mean = localization::meanKindFromString(vm["mean"].as<std::string>());
  overrideSwitch(vm, "floor-noise", p.floor_noise);
  override(vm, "refit-every", p.refit_every);
  override(vm, "refit-growth", p.refit_growth);
  overrideSwitch(vm, "refit-cold", p.refit_cold);
  override(vm, "restarts", p.restarts);
  override(vm, "warm-restarts", p.warm_restarts);
  override(vm, "max-fit-iterations", p.max_fit_iterations);
  override(vm, "warm-max-fit-iterations", p.warm_max_fit_iterations);
  overrideSwitch(vm, "exploit", p.exploit);
  override(vm, "exploit-radius", p.exploit_radius_m);
  override(vm, "region-beta", p.region_beta);
  override(vm, "local-every", p.local_every);
  override(vm, "local-radius", p.local_radius_m);
  override(vm, "local-patience", p.local_patience);
  override(vm, "b0", p.initial_readings);
  override(vm, "bn", p.readings_per_iteration);
  override(vm, "delta", p.budget_steps);
  override(vm, "lambda-len", p.lambda_len);
  override(vm, "lambda-info", p.lambda_info);
  override(vm, "noise-variance", p.noise_variance_db2);
  override(vm, "acquisition", p.acquisition);
  override(vm, "connectivity", p.connectivity);
  override(vm, "exact-max-readings", p.exact_max_readings);
  override(vm, "inducing-max", p.inducing_max);
  override(vm, "lml-max-cells", p.lml_max_cells);
  override(vm, "outlier-gate", p.outlier_gate);
  override(vm, "outlier-gate-db", p.outlier_gate_db);
  override(vm, "outlier-dof", p.outlier_dof);
  override(vm, "max-jammers", p.max_jammers);
  override(vm, "peak-prominence", p.peak_prominence_db);
  override(vm, "peak-floor-margin", p.peak_floor_margin_db);
  override(vm, "lobe-margin", p.lobe_margin_db);
  override(vm, "lobe-ref-distance", p.lobe_ref_distance_m);
  overrideSwitch(vm, "search-jammers", p.search_jammers);
  override(vm, "search-evidence", p.search_evidence_db);
  override(vm, "search-evidence-patience", p.search_evidence_patience);
  override(vm, "search-scan-gain", p.search_scan_gain);
  Sensing& s = o.sensing;
  s.mode = sensingModeFromString(vm["sensing"].as<std::string>());
  override(vm, "reading-spacing", s.reading_spacing_m);
  if (vm.count("reading-spacing") && s.mode != SensingMode::kPath)
    throw cli::UsageError("--reading-spacing needs --sensing path");
  s.noise.model = field::noiseModelFromString(vm["noise-model"].as<std::string>());
  override(vm, "noise-sigma", s.noise.sigma_db);
  override(vm, "noise-rho", s.noise.rho);
  override(vm, "receiver-offset", s.noise.offset_sd_db);
  override(vm, "outlier-rate", s.noise.outlier_rate);
  o.team.robots = vm["robots"].as<int>();
  o.team.coordination = coordinationFromString(vm["coordination"].as<std::string>());
  override(vm, "team-hallucinations", p.team_hallucinations);
  try
  {
    localization::validate(p);
  }
  catch (const std::invalid_argument& e)
  {
    throw cli::UsageError(e.what());
  }
  if (o.out.empty())
    throw cli::UsageError("--out OUT is required");
  if (o.merge_inputs.empty() && o.scenarios.empty())
    throw cli::UsageError("--scenario DIR is required");
  return o;
}

int evalMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  return cli::run("ajl_eval", err, [&]() {
    const EvalOptions o = parseEvalArgs(args);
    if (o.help)
    {
      out << evalHelp();
      return cli::kExitOk;
    }
    runEvaluation(o, err);
    return cli::kExitOk;
  });
}

}  // namespace evaluation
}  // namespace active_jammer_localization
