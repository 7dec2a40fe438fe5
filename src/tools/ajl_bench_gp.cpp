// SPDX-License-Identifier: BSD-3-Clause
// ajl_bench_gp: the C++ side of scripts/bench_gp (timings of fit, predict and the BO loop under a refit policy).
//
//   ajl_bench_gp --features F.csv --train T.csv [--sizes 35,100,200] [--restarts 3] [--repeats 3]
//                [--loop-initial 35] [--loop-iterations 80] [--loop-batch 2] [--seed 0]
//                [--policy best[,paper]] [--refit-every K] [--refit-growth G] [--refit-cold on|off]
//                [--warm-restarts K] [--max-fit-iterations K] [--warm-max-fit-iterations K]   (--help for all)
//
// F.csv: rows "px,py,z" (the query rows, all of F); T.csv: rows "px,py,z,y" (readings in draw order, y in dBm).
// Prints one line per measurement: "fit n=.. seconds=.. lml=..", "predict n=.. seconds=..", and one "loop policy=.."
// line per refit policy: the refit policy of that ajl_eval profile (gp::RefitPolicy, as the localizer runs it), with
// the --refit-*/--warm-*/--max-fit-* flags and --restarts overriding its fields; its schedule= field lists each
// update's decision (C cold refit, W warm refit, . incremental) so that scripts/bench_gp can replay it in sklearn.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/gp/exact_gp_surrogate.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/localization/localizer_params.h"

namespace cli = active_jammer_localization::cli;
namespace gp = active_jammer_localization::gp;
namespace localization = active_jammer_localization::localization;

namespace
{
Eigen::MatrixXd readCsv(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("ajl_bench_gp: cannot open " + path);
  }
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty())
    {
      continue;
    }
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
    {
      r.push_back(std::stod(cell));
    }
    rows.push_back(r);
  }
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (std::size_t k = 0; k < rows[i].size(); ++k)
    {
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i][k];
    }
  }
  return M;
}

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/** An override of a profile's refit field from its flag, when the flag was given. */
template <typename T, typename Field>
void overrideField(const boost::program_options::variables_map& vm, const char* flag, Field field,
                   std::vector<std::function<void(localization::LocalizerParams&)>>& overrides)
{
  if (vm.count(flag))
    overrides.push_back([field, v = vm[flag].as<T>()](localization::LocalizerParams& p) { p.*field = v; });
}

int run(const std::vector<std::string>& args)
{
  namespace po = boost::program_options;
  using LP = localization::LocalizerParams;
  std::string features_path, train_path, sizes_text = "35,100,200", policies_text = "best";
  int restarts = 3, repeats = 3, loop_initial = 35, loop_iterations = 80, loop_batch = 2;
  unsigned seed = 0;
  cli::CommandLine cl("ajl_bench_gp --features F.csv --train T.csv [options]",
                      "The C++ side of scripts/bench_gp: timings of fit, predict and the BO loop under a refit policy,\n"
                      "one line per measurement on stdout.");
  cl.options().add_options()
      ("features", po::value<std::string>(&features_path)->value_name("F.csv"),
       "query rows px,py,z (all of F; required)")
      ("train", po::value<std::string>(&train_path)->value_name("T.csv"),
       "readings px,py,z,y in draw order (y in dBm; required)")
      ("sizes", po::value<std::string>(&sizes_text)->default_value(sizes_text)->value_name("LIST"),
       "training sizes of the fit/predict timings")
      ("restarts", po::value<int>(&restarts)->default_value(restarts)->value_name("R")
                       ->notifier(cli::atLeast("--restarts", 0)),
       "random restarts of a fit (given: also the loop's cold restarts)")
      ("repeats", po::value<int>(&repeats)->default_value(repeats)->value_name("N")
                      ->notifier(cli::atLeast("--repeats", 1)),
       "timed repeats (the median counts)")
      ("loop-initial", po::value<int>(&loop_initial)->default_value(loop_initial)->value_name("N")
                           ->notifier(cli::atLeast("--loop-initial", 1)),
       "readings of the loop's first update")
      ("loop-iterations", po::value<int>(&loop_iterations)->default_value(loop_iterations)->value_name("N")
                              ->notifier(cli::atLeast("--loop-iterations", 0)),
       "batches of the loop")
      ("loop-batch", po::value<int>(&loop_batch)->default_value(loop_batch)->value_name("B")
                         ->notifier(cli::atLeast("--loop-batch", 1)),
       "readings per batch")
      ("seed", po::value<unsigned>(&seed)->default_value(seed)->value_name("S"), "seed of the restarts")
      ("policy", po::value<std::string>(&policies_text)->default_value(policies_text)->value_name("best[,paper]"),
       "refit policies of these ajl_eval profiles, one loop line each");
  // Refit-policy flags: the ajl_eval flags of the same LocalizerParams fields, applied on top of each profile.
  cl.group("Refit policy overrides (default: the profile's value)").add_options()
      ("refit-every", po::value<int>()->value_name("K")->notifier(cli::atLeast("--refit-every", 1)),
       "refit at least every K-th update")
      ("refit-growth", po::value<double>()->value_name("G")->notifier(cli::atLeast("--refit-growth", 0.0)),
       "also refit when the data grew by this fraction")
      ("refit-cold", po::value<cli::OnOff>()->value_name("on|off"), "refits start from the initial hyperparameters")
      ("warm-restarts", po::value<int>()->value_name("R")->notifier(cli::atLeast("--warm-restarts", 0)),
       "random restarts of a warm refit")
      ("max-fit-iterations", po::value<int>()->value_name("N")->notifier(cli::atLeast("--max-fit-iterations", 1)),
       "L-BFGS-B iterations per start of a cold fit")
      ("warm-max-fit-iterations", po::value<int>()->value_name("N")
                                      ->notifier(cli::atLeast("--warm-max-fit-iterations", 1)),
       "L-BFGS-B iterations per start of a warm refit");
  po::variables_map vm;
  if (!cl.parse(args, std::cout, vm))
    return cli::kExitOk;
  if (features_path.empty() || train_path.empty())
    throw cli::UsageError("--features and --train are required");
  const std::vector<int> sizes = cli::parseIntList("--sizes", sizes_text);
  const std::vector<std::string> policies = cli::splitList(policies_text);
  for (const std::string& p : policies)
    cli::oneOf("--policy", {"best", "paper"})(p);
  std::vector<std::function<void(LP&)>> overrides;
  if (!vm["restarts"].defaulted())
    overrides.push_back([restarts](LP& p) { p.restarts = restarts; });
  overrideField<int>(vm, "refit-every", &LP::refit_every, overrides);
  overrideField<double>(vm, "refit-growth", &LP::refit_growth, overrides);
  if (vm.count("refit-cold"))
    overrides.push_back([c = vm["refit-cold"].as<cli::OnOff>().value](LP& p) { p.refit_cold = c; });
  overrideField<int>(vm, "warm-restarts", &LP::warm_restarts, overrides);
  overrideField<int>(vm, "max-fit-iterations", &LP::max_fit_iterations, overrides);
  overrideField<int>(vm, "warm-max-fit-iterations", &LP::warm_max_fit_iterations, overrides);
  {
    const Eigen::MatrixXd F = readCsv(features_path);
    const Eigen::MatrixXd T = readCsv(train_path);
    if (F.cols() != 3 || T.cols() != 4)
    {
      throw std::runtime_error("ajl_bench_gp: features need 3 columns, training rows 4");
    }
    const Eigen::MatrixXd X = T.leftCols(3);
    const Eigen::VectorXd y = T.col(3);
    Eigen::VectorXd mean, var;

    for (int n : sizes)
    {
      if (n > X.rows())
      {
        throw std::runtime_error("ajl_bench_gp: not enough training rows for n = " + std::to_string(n));
      }
      std::vector<double> fit_t, pred_t;
      double lml = 0.0;
      int evals = 0;
      gp::GpRegressor fitted;
      for (int r = 0; r < repeats; ++r)
      {
        gp::GpRegressor model;  // default two-scale kernel and initial values, as the sklearn side
        gp::FitParams fp;
        fp.restarts = restarts;
        fp.seed = seed;
        const double t0 = now();
        model.fit(X.topRows(n), y.head(n));
        const gp::FitResult res = gp::HyperparameterFitter(fp).fit(model);
        fit_t.push_back(now() - t0);
        lml = res.lml;
        evals = res.evaluations;
        fitted = model;
      }
      for (int r = 0; r < repeats; ++r)
      {
        const double t0 = now();
        fitted.predict(F, mean, var);
        const Eigen::VectorXd sd = var.cwiseSqrt();  // as return_std
        pred_t.push_back(now() - t0);
        if (!sd.allFinite())
        {
          throw std::runtime_error("non-finite std");
        }
      }
      std::printf("fit n=%d seconds=%.6f lml=%.6f evaluations=%d\n", n, median(fit_t), lml, evals);
      std::printf("predict n=%d rows=%ld seconds=%.6f\n", n, static_cast<long>(F.rows()), median(pred_t));
    }

    // The loop: loop_initial readings, then loop_iterations batches of loop_batch, each through the surrogate the
    // localizer uses (refit policy, rank-b posterior updates between refits), with mean + std over F after every
    // update (what the BO loop needs for the acquisition).
    const int total = loop_initial + loop_batch * loop_iterations;
    if (total > X.rows())
    {
      throw std::runtime_error("ajl_bench_gp: not enough training rows for the loop");
    }
    for (const std::string& policy : policies)
    {
      localization::LocalizerParams profile = localization::profileByName(policy);
      for (const auto& o : overrides)
      {
        o(profile);
      }
      const gp::RefitParams refit = profile;  // the profile's refit fields
      gp::SurrogateParams sp;
      sp.refit = refit;
      sp.fit.seed = seed;
      sp.capacity = total;
      const double t0 = now();
      gp::ExactGpSurrogate surrogate(gp::GpRegressor(), F, sp);
      double update_ms = 0.0;
      std::string schedule;
      for (int it = 0; it <= loop_iterations; ++it)
      {
        const int start = it == 0 ? 0 : loop_initial + loop_batch * (it - 1);
        const int count = it == 0 ? loop_initial : loop_batch;
        const gp::SurrogateUpdate u = surrogate.update(X.middleRows(start, count), y.segment(start, count),
                                                       Eigen::VectorXd());
        update_ms += u.fit_ms;
        schedule += u.decision.refit ? (u.decision.cold ? 'C' : 'W') : '.';
        const Eigen::VectorXd sd = surrogate.variance().cwiseSqrt();  // as return_std
        if (!sd.allFinite())
        {
          throw std::runtime_error("non-finite std in the loop");
        }
      }
      const double loop_t = now() - t0;
      // LML of the final data under the final hyperparameters, normalised like sklearn (scaling of all data): the
      // last refit may be a few batches old.
      gp::GpRegressor final_model(surrogate.model());
      final_model.fit(surrogate.model().X(), surrogate.model().y(), surrogate.model().noiseScale());
      std::printf("loop policy=%s iterations=%d n_final=%ld seconds=%.6f update_seconds=%.6f refits=%d "
                  "full_predicts=%ld lml=%.6f restarts=%d warm_restarts=%d max_fit_iterations=%d "
                  "warm_max_fit_iterations=%d schedule=%s\n",
                  policy.c_str(), loop_iterations, static_cast<long>(surrogate.size()), loop_t, update_ms / 1000.0,
                  surrogate.refitPolicy().refits(), surrogate.posterior().rebuilds(),
                  final_model.logMarginalLikelihood(), refit.restarts, refit.warm_restarts, refit.max_fit_iterations,
                  refit.warm_max_fit_iterations, schedule.c_str());
    }
  }
  return cli::kExitOk;
}
}  // namespace

int main(int argc, char** argv)
{
  return cli::run("ajl_bench_gp", std::cerr, [&] { return run(cli::arguments(argc, argv)); });
}
