// SPDX-License-Identifier: BSD-3-Clause
// ajl_bench_gp: the C++ side of scripts/bench_gp (timings of fit, predict and the BO-loop update policy).
//
//   ajl_bench_gp --features F.csv --train T.csv [--sizes 35,100,200] [--restarts 3] [--repeats 3]
//                [--loop-initial 35] [--loop-iterations 80] [--loop-batch 2] [--seed 0]   (--help for all)
//
// F.csv: rows "px,py,z" (the query rows, all of F); T.csv: rows "px,py,z,y" (readings in draw order, y in dBm).
// Prints one line per measurement: "fit n=.. seconds=.. lml=..", "predict n=.. seconds=..", "loop ...".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/posterior_cache.h"
#include "active_jammer_localization/gp/sequential_gp.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"

namespace cli = active_jammer_localization::cli;
namespace gp = active_jammer_localization::gp;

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

int run(const std::vector<std::string>& args)
{
  namespace po = boost::program_options;
  std::string features_path, train_path, sizes_text = "35,100,200";
  int restarts = 3, repeats = 3, loop_initial = 35, loop_iterations = 80, loop_batch = 2;
  unsigned seed = 0;
  const gp::FitParams defaults;
  int refit_every = defaults.refit_every, warm_restarts = defaults.warm_restarts;
  double min_gain = defaults.min_lml_gain;
  cli::CommandLine cl("ajl_bench_gp --features F.csv --train T.csv [options]",
                     "The C++ side of scripts/bench_gp: timings of fit, predict and the BO-loop update policy,\n"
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
       "random restarts of a fit")
      ("repeats", po::value<int>(&repeats)->default_value(repeats)->value_name("N")
                      ->notifier(cli::atLeast("--repeats", 1)),
       "timed repeats (the median counts)")
      ("loop-initial", po::value<int>(&loop_initial)->default_value(loop_initial)->value_name("N")
                           ->notifier(cli::atLeast("--loop-initial", 1)),
       "readings of the loop's cold fit")
      ("loop-iterations", po::value<int>(&loop_iterations)->default_value(loop_iterations)->value_name("N")
                              ->notifier(cli::atLeast("--loop-iterations", 0)),
       "batches of the loop")
      ("loop-batch", po::value<int>(&loop_batch)->default_value(loop_batch)->value_name("B")
                         ->notifier(cli::atLeast("--loop-batch", 1)),
       "readings per batch")
      ("seed", po::value<unsigned>(&seed)->default_value(seed)->value_name("S"), "seed of the restarts")
      ("refit-every", po::value<int>(&refit_every)->default_value(refit_every)->value_name("K")
                          ->notifier(cli::atLeast("--refit-every", 1)),
       "loop policy: refit at least every K-th batch")
      ("min-lml-gain", po::value<double>(&min_gain)->default_value(min_gain)->value_name("G")
                           ->notifier(cli::notNan("--min-lml-gain")),
       "loop policy: adopt a refit only when the LML gains this much")
      ("warm-restarts", po::value<int>(&warm_restarts)->default_value(warm_restarts)->value_name("R")
                            ->notifier(cli::atLeast("--warm-restarts", 0)),
       "loop policy: random restarts of a warm refit");
  po::variables_map vm;
  if (!cl.parse(args, std::cout, vm))
    return cli::kExitOk;
  if (features_path.empty() || train_path.empty())
    throw cli::UsageError("--features and --train are required");
  const std::vector<int> sizes = cli::parseIntList("--sizes", sizes_text);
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

    // The loop: cold fit on loop_initial readings, then loop_iterations batches with the default policy,
    // predicting mean + std over F after every update (what the BO loop needs for the acquisition).
    const int total = loop_initial + loop_batch * loop_iterations;
    if (total > X.rows())
    {
      throw std::runtime_error("ajl_bench_gp: not enough training rows for the loop");
    }
    gp::FitParams fp;
    fp.restarts = restarts;
    fp.seed = seed;
    fp.refit_every = refit_every;
    fp.warm_restarts = warm_restarts;
    fp.min_lml_gain = min_gain;
    const double t0 = now();
    gp::SequentialGp seq(gp::GpRegressor(), fp);
    gp::PosteriorCache cache(F);  // mean + variance over F, extended incrementally between refits
    seq.initialize(X.topRows(loop_initial), y.head(loop_initial));
    cache.update(seq.model());
    double fit_time = 0.0;
    for (int it = 0; it < loop_iterations; ++it)
    {
      const double ta = now();
      seq.add(X.middleRows(loop_initial + loop_batch * it, loop_batch), y.segment(loop_initial + loop_batch * it, loop_batch));
      fit_time += now() - ta;
      cache.update(seq.model());
      const Eigen::VectorXd sd = cache.variance().cwiseSqrt();
      if (!sd.allFinite())
      {
        throw std::runtime_error("non-finite std in the loop");
      }
    }
    const double loop_t = now() - t0;
    // LML of the final data at the policy's hyperparameters (the last refit may be a few batches old).
    // LML of the final data under our final hyperparameters, normalised like sklearn (scaling of all data).
    gp::GpRegressor final_model(seq.model());
    final_model.fit(seq.model().X(), seq.model().y(), seq.model().noiseScale());
    std::printf("loop iterations=%d n_final=%ld seconds=%.6f update_seconds=%.6f refits=%d adopted=%d "
                "full_predicts=%ld lml=%.6f\n",
                loop_iterations, static_cast<long>(seq.model().size()), loop_t, fit_time, seq.refits(),
                seq.adoptedRefits(), cache.fullUpdates(), final_model.logMarginalLikelihood());
  }
  return cli::kExitOk;
}
}  // namespace

int main(int argc, char** argv)
{
  return cli::run("ajl_bench_gp", std::cerr, [&] { return run(cli::arguments(argc, argv)); });
}
