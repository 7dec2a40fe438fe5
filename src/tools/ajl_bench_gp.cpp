// SPDX-License-Identifier: BSD-3-Clause
// ajl_bench_gp: the C++ side of scripts/bench_gp (timings of fit, predict and the BO loop under a refit policy).
//
//   ajl_bench_gp --features F.csv --train T.csv [--sizes 35,100,200] [--restarts 3] [--repeats 3]
//                [--loop-initial 35] [--loop-iterations 80] [--loop-batch 2] [--seed 0]
//                [--policy best[,paper]] [--refit-every K] [--refit-growth G] [--refit-cold 0|1]
//                [--warm-restarts K] [--max-fit-iterations K] [--warm-max-fit-iterations K]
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

#include "active_jammer_localization/gp/exact_gp_surrogate.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/localization/localizer_params.h"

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

std::vector<std::string> splitList(const std::string& s)
{
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    v.push_back(item);
  }
  return v;
}

std::vector<int> parseList(const std::string& s)
{
  std::vector<int> v;
  for (const std::string& item : splitList(s))
  {
    v.push_back(std::stoi(item));
  }
  return v;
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
}  // namespace

int main(int argc, char** argv)
{
  std::string features_path, train_path;
  std::vector<int> sizes{35, 100, 200};
  int restarts = 3, repeats = 3, loop_initial = 35, loop_iterations = 80, loop_batch = 2;
  unsigned seed = 0;
  std::vector<std::string> policies{"best"};
  // Refit-policy flags: the ajl_eval flags of the same LocalizerParams fields, applied on top of each profile.
  std::vector<std::function<void(localization::LocalizerParams&)>> overrides;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--features") features_path = v;
    else if (k == "--train") train_path = v;
    else if (k == "--sizes") sizes = parseList(v);
    else if (k == "--restarts")
    {
      restarts = std::stoi(v);  // the fit timings' restarts and the loop's cold restarts
      overrides.push_back([r = restarts](localization::LocalizerParams& p) { p.restarts = r; });
    }
    else if (k == "--repeats") repeats = std::stoi(v);
    else if (k == "--loop-initial") loop_initial = std::stoi(v);
    else if (k == "--loop-iterations") loop_iterations = std::stoi(v);
    else if (k == "--loop-batch") loop_batch = std::stoi(v);
    else if (k == "--seed") seed = static_cast<unsigned>(std::stoul(v));
    else if (k == "--policy") policies = splitList(v);
    else if (k == "--refit-every")
      overrides.push_back([n = std::stoi(v)](localization::LocalizerParams& p) { p.refit_every = n; });
    else if (k == "--refit-growth")
      overrides.push_back([g = std::stod(v)](localization::LocalizerParams& p) { p.refit_growth = g; });
    else if (k == "--refit-cold")
      overrides.push_back([c = v == "1" || v == "true"](localization::LocalizerParams& p) { p.refit_cold = c; });
    else if (k == "--warm-restarts")
      overrides.push_back([n = std::stoi(v)](localization::LocalizerParams& p) { p.warm_restarts = n; });
    else if (k == "--max-fit-iterations")
      overrides.push_back([n = std::stoi(v)](localization::LocalizerParams& p) { p.max_fit_iterations = n; });
    else if (k == "--warm-max-fit-iterations")
      overrides.push_back([n = std::stoi(v)](localization::LocalizerParams& p) { p.warm_max_fit_iterations = n; });
    else
    {
      std::cerr << "ajl_bench_gp: unknown option " << k << "\n";
      return 2;
    }
  }
  try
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
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
