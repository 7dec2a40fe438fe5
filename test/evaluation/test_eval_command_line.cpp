// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/eval_command_line.h"
#include "test_support.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;

namespace
{
std::string error(const std::vector<std::string>& args)
{
  return ajl_test_support::errorOf<cli::UsageError>([&] { parseEvalArgs(args); });
}

/** The error of args plus a valid --scenario and --out. */
std::string parseError(std::vector<std::string> args)
{
  args.insert(args.end(), {"--scenario", "x", "--out", "o"});
  return error(args);
}
}  // namespace

TEST(EvalCommandLine, DefaultsAreTheContractsAndTheBestProfile)
{
  const EvalOptions o = parseEvalArgs({"--scenario", "a,b", "--scenario", "c", "--out", "o"});
  EXPECT_EQ(o.scenarios, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(o.methods, (std::vector<std::string>{"aucb", "aucb_inf", "rm", "ris"}));
  EXPECT_EQ(o.trials, 100);
  EXPECT_EQ(o.profile, "best");
  EXPECT_EQ(o.params.iterations, 80);
  EXPECT_EQ(o.seed, 1u);
  EXPECT_EQ(o.jobs, 1);
  EXPECT_EQ(o.at_iteration, 30);
  EXPECT_EQ(o.shard_index, 1);
  EXPECT_EQ(o.shard_count, 1);
  EXPECT_TRUE(o.plots);
  EXPECT_TRUE(o.progress);
  EXPECT_TRUE(o.kappa_sweep.empty());
  EXPECT_TRUE(o.params.floor_noise);  // best profile
  EXPECT_DOUBLE_EQ(o.params.kappa, 2.0);
}

TEST(EvalCommandLine, ParsesProfilesAndOverrides)
{
  const EvalOptions paper = parseEvalArgs({"--scenario", "x", "--out", "o", "--profile", "paper"});
  EXPECT_EQ(paper.params.mean, localization::MeanKind::Zero);
  EXPECT_EQ(paper.params.refit_every, 1);
  EXPECT_FALSE(paper.params.floor_noise);
  const EvalOptions best =
      parseEvalArgs({"--scenario", "x", "--out", "o", "--mean", "log_distance", "--exploit", "off", "--kappa", "1.5",
                     "--delta", "inf", "--shard", "2/3", "--jobs", "2", "--floor-noise", "off", "--refit-every", "4",
                     "--b0", "10", "--bn", "3", "--lambda-len", "2", "--lambda-info", "1", "--noise-variance", "4",
                     "--acquisition", "ei", "--connectivity", "4", "--local-every", "0", "--iterations", "12",
                     "--seed", "9", "--methods", "rm", "--no-plots", "--no-progress"});
  EXPECT_EQ(best.profile, "best");
  EXPECT_EQ(best.params.mean, localization::MeanKind::LogDistance);
  EXPECT_FALSE(best.params.exploit);
  EXPECT_FALSE(best.params.floor_noise);
  EXPECT_DOUBLE_EQ(best.params.kappa, 1.5);
  EXPECT_TRUE(std::isinf(best.params.budget_steps));
  EXPECT_EQ(best.params.refit_every, 4);
  EXPECT_EQ(best.params.initial_readings, 10);
  EXPECT_EQ(best.params.readings_per_iteration, 3);
  EXPECT_DOUBLE_EQ(best.params.lambda_len, 2.0);
  EXPECT_DOUBLE_EQ(best.params.lambda_info, 1.0);
  ASSERT_TRUE(best.params.noise_variance_db2.has_value());
  EXPECT_DOUBLE_EQ(*best.params.noise_variance_db2, 4.0);
  EXPECT_EQ(best.params.acquisition, "ei");
  EXPECT_EQ(best.params.connectivity, 4);
  EXPECT_EQ(best.params.local_every, 0);
  EXPECT_EQ(best.params.iterations, 12);
  EXPECT_EQ(best.seed, 9u);
  EXPECT_EQ(best.methods, std::vector<std::string>{"rm"});
  EXPECT_EQ(best.shard_index, 2);
  EXPECT_EQ(best.shard_count, 3);
  EXPECT_EQ(best.jobs, 2);
  EXPECT_FALSE(best.plots);
  EXPECT_FALSE(best.progress);
  // Overrides not given keep the profile's values.
  EXPECT_EQ(best.params.refit_growth, localization::bestProfile().refit_growth);
  EXPECT_GE(parseEvalArgs({"--scenario", "x", "--out", "o", "--jobs", "0"}).jobs, 1);  // 0 = all cores
}

TEST(EvalCommandLine, SeveralJammersSettings)
{
  const EvalOptions d = parseEvalArgs({"--scenario", "x", "--out", "o"});
  EXPECT_EQ(d.params.max_jammers, 4);
  const EvalOptions o = parseEvalArgs({"--scenario", "x", "--out", "o", "--max-jammers", "2", "--peak-prominence", "5",
                                       "--peak-floor-margin", "12", "--lobe-margin", "15", "--lobe-ref-distance",
                                       "1.5"});
  EXPECT_EQ(o.params.max_jammers, 2);
  EXPECT_DOUBLE_EQ(o.params.peak_prominence_db, 5.0);
  EXPECT_DOUBLE_EQ(o.params.peak_floor_margin_db, 12.0);
  EXPECT_DOUBLE_EQ(o.params.lobe_margin_db, 15.0);
  EXPECT_DOUBLE_EQ(o.params.lobe_ref_distance_m, 1.5);
  EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--max-jammers", "0"}), cli::UsageError);
  EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--lobe-ref-distance", "0"}), cli::UsageError);
  EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--lobe-margin", "inf"}), cli::UsageError);
  EXPECT_DOUBLE_EQ(d.params.search_evidence_db, 5.0);
  EXPECT_DOUBLE_EQ(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-evidence", "-1000"}).params.search_evidence_db,
                   -1000.0);
  EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-evidence", "nan"}), cli::UsageError);
  EXPECT_EQ(d.params.search_evidence_patience, localization::LocalizerParams().search_evidence_patience);
  EXPECT_EQ(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-evidence-patience", "7"})
                .params.search_evidence_patience,
            7);
  EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-evidence-patience", "-1"}),
               cli::UsageError);
  EXPECT_DOUBLE_EQ(d.params.search_scan_gain, localization::LocalizerParams().search_scan_gain);
  EXPECT_DOUBLE_EQ(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-scan-gain", "0"}).params.search_scan_gain,
                   0.0);
  for (const char* bad : {"-1", "inf", "nan"})
    EXPECT_THROW(parseEvalArgs({"--scenario", "x", "--out", "o", "--search-scan-gain", bad}), cli::UsageError);
}

TEST(EvalCommandLine, SweepAndMerge)
{
  const EvalOptions sweep =
      parseEvalArgs({"--scenario", "x", "--out", "o", "--kappa-sweep", "0.1,0.5,1,2,3,5,10", "--at-iteration", "20"});
  EXPECT_EQ(sweep.kappa_sweep, (std::vector<double>{0.1, 0.5, 1, 2, 3, 5, 10}));
  EXPECT_EQ(sweep.at_iteration, 20);
  const EvalOptions merge = parseEvalArgs({"--merge", "all", "s1", "s2", "--no-plots"});
  EXPECT_EQ(merge.out, "all");
  EXPECT_EQ(merge.merge_inputs, (std::vector<std::string>{"s1", "s2"}));
  EXPECT_FALSE(merge.plots);
}

TEST(EvalCommandLine, SensingAndReceiverNoise)
{
  const EvalOptions d = parseEvalArgs({"--scenario", "x", "--out", "o"});
  EXPECT_EQ(d.sensing.mode, SensingMode::kWaypoints);  // the paper's, and today's default
  EXPECT_EQ(d.sensing.noise.model, field::NoiseModel::kIid);
  EXPECT_DOUBLE_EQ(d.sensing.noise.outlier_rate, 0.0);
  const EvalOptions o = parseEvalArgs({"--scenario", "x", "--out", "o", "--sensing", "path", "--reading-spacing",
                                       "1.5", "--noise-model", "ar1", "--noise-sigma", "5", "--noise-rho", "0.8",
                                       "--receiver-offset", "2", "--outlier-rate", "0.01", "--outlier-gate", "4",
                                       "--exact-max-readings", "100", "--inducing-max", "50"});
  EXPECT_EQ(o.sensing.mode, SensingMode::kPath);
  EXPECT_DOUBLE_EQ(o.sensing.reading_spacing_m, 1.5);
  EXPECT_EQ(o.sensing.noise.model, field::NoiseModel::kAr1);
  EXPECT_DOUBLE_EQ(o.sensing.noise.sigma_db, 5.0);
  EXPECT_DOUBLE_EQ(o.sensing.noise.rho, 0.8);
  EXPECT_DOUBLE_EQ(o.sensing.noise.offset_sd_db, 2.0);
  EXPECT_DOUBLE_EQ(o.sensing.noise.outlier_rate, 0.01);
  EXPECT_DOUBLE_EQ(o.params.outlier_gate, 4.0);
  EXPECT_EQ(o.params.exact_max_readings, 100);
  EXPECT_EQ(o.params.inducing_max, 50);
}

TEST(EvalCommandLine, Teams)
{
  const EvalOptions d = parseEvalArgs({"--scenario", "x", "--out", "o"});
  EXPECT_EQ(d.team.robots, 1);
  EXPECT_EQ(d.team.coordination, Coordination::kCoordinated);
  const EvalOptions o = parseEvalArgs({"--scenario", "x", "--out", "o", "--robots", "3", "--coordination",
                                       "independent", "--team-hallucinations", "2"});
  EXPECT_EQ(o.team.robots, 3);
  EXPECT_EQ(o.team.coordination, Coordination::kIndependent);
  EXPECT_EQ(o.params.team_hallucinations, 2);
}

TEST(EvalCommandLine, RejectionsNameTheFlag)
{
  struct Case
  {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"--bogus"}, "--bogus"},
      {{"--trial", "3"}, "--trial"},  // no completion to --trials
      {{"--trials", "0"}, "--trials must be >= 1"},
      {{"--trials", "2.5"}, "--trials"},
      {{"--iterations", "-1"}, "--iterations must be >= 0"},
      {{"--jobs", "-2"}, "--jobs"},
      {{"--methods", "aucb,teleport"}, "teleport"},
      {{"--methods", ","}, "--methods: empty list"},
      {{"--profile", "fast"}, "--profile"},
      {{"--kappa", "-1"}, "--kappa"},
      {{"--kappa-sweep", "1,x"}, "--kappa-sweep"},
      {{"--kappa-sweep", "1,-2"}, "--kappa-sweep"},
      {{"--delta", "0.5"}, "--delta must be >= 1"},
      {{"--delta", "nan"}, "--delta"},
      {{"--exploit", "maybe"}, "--exploit"},
      {{"--connectivity", "6"}, "--connectivity must be 4 or 8"},
      {{"--noise-variance", "0"}, "--noise-variance must be finite and > 0"},
      {{"--sensing", "drive"}, "--sensing"},
      {{"--reading-spacing", "2"}, "--reading-spacing needs --sensing path"},
      {{"--sensing", "path", "--reading-spacing", "0"}, "--reading-spacing must be finite and > 0"},
      {{"--noise-model", "pink"}, "--noise-model"},
      {{"--noise-rho", "1"}, "--noise-rho must be in (-1, 1)"},
      {{"--outlier-rate", "1.5"}, "--outlier-rate"},
      {{"--acquisition", "greedy"}, "--acquisition"},
      {{"--mean", "quadratic"}, "--mean"},
      {{"--shard", "3/2"}, "--shard"},
      {{"--shard", "1-2"}, "--shard"},
      {{"--shard", "a/2"}, "--shard"},
      {{"--bn", "0"}, "--bn"},
      {{"--refit-every", "0"}, "--refit-every"},
      {{"--local-radius", "-3"}, "--local-radius"},
      {{"--plot-script", "/nonexistent/plot.py"}, "--plot-script"},
      {{"--seed"}, "--seed"},
      {{"extra"}, "unexpected argument 'extra'"},
      {{"--trials", "2", "--trials", "3"}, "--trials"},
      {{"--robots", "0"}, "--robots must be >= 1"},
      {{"--coordination", "swarm"}, "--coordination"},
      {{"--team-hallucinations", "0"}, "--team-hallucinations"},
      {{"--lambda-info", "5"}, "lambda"},  // the localizer's own check (lambda_len > lambda_info)
  };
  for (const Case& c : cases)
  {
    const std::string msg = parseError(c.args);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "args " << c.args.front() << ": '" << msg << "'";
  }
  EXPECT_NE(error({"--scenario", "x"}).find("--out"), std::string::npos);
  EXPECT_NE(error({"--out", "o"}).find("--scenario"), std::string::npos);
  EXPECT_NE(error({"--merge", "o"}).find("no input"), std::string::npos);
  EXPECT_NE(error({"--merge", "o", "a", "--out", "p"}).find("--out"), std::string::npos);
  EXPECT_TRUE(parseEvalArgs({"--help"}).help);
  EXPECT_TRUE(parseEvalArgs({"-h"}).help);
}

TEST(EvalCommandLine, HelpListsEveryFlagWithItsDefault)
{
  const std::string help = evalHelp();
  EXPECT_EQ(help.rfind("usage: ajl_eval --scenario DIR", 0), 0u) << help;
  for (const char* flag : {"--scenario", "--methods", "--trials", "--iterations", "--profile", "--kappa",
                           "--kappa-sweep", "--at-iteration", "--seed", "--jobs", "--out", "--shard", "--merge",
                           "--no-plots", "--no-progress", "--plot-script", "--mean", "--floor-noise",
                           "--refit-every", "--refit-growth", "--refit-cold", "--restarts", "--warm-restarts",
                           "--max-fit-iterations", "--warm-max-fit-iterations", "--exploit", "--exploit-radius",
                           "--local-every", "--local-radius", "--local-patience", "--region-beta", "--b0", "--bn",
                           "--delta", "--lambda-len", "--lambda-info", "--noise-variance", "--acquisition",
                           "--connectivity", "--sensing", "--reading-spacing", "--noise-model", "--noise-sigma",
                           "--noise-rho", "--receiver-offset", "--outlier-rate", "--outlier-gate",
                           "--exact-max-readings", "--inducing-max", "--lml-max-cells", "--max-jammers",
                           "--peak-prominence", "--peak-floor-margin", "--lobe-margin", "--lobe-ref-distance",
                           "--search-jammers", "--search-evidence", "--search-evidence-patience"})
    EXPECT_NE(help.find(std::string(flag) + " "), std::string::npos) << flag;
  EXPECT_NE(help.find("(=100)"), std::string::npos);  // --trials' default
  EXPECT_NE(help.find("(=aucb,aucb_inf,rm,ris)"), std::string::npos);
}
