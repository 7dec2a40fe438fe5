// SPDX-License-Identifier: BSD-3-Clause
// ajl_gp_floor_study: what the floor-reading treatments do to the GP fit (numbers in docs/GP.md).
//
//   ajl_gp_floor_study --cells F.csv --floor -110 --jammer px,py --length-scale L [--n 100] [--trials 10]
//
// F.csv rows "px,py,z,truth_dbm" for every cell of F (scripts/bench_gp --dump DIR writes it). Per trial: n cells
// drawn uniformly from F, y = truth + N(0, 2.5). Variants: all readings with equal noise; floor readings
// (y <= floor + 3.2 dB) with noise x10 and x100; floor readings dropped; the physics mean with x10.
// Metrics: RMSE of the posterior mean over F and over the cells above the floor, distance from the
// argmax of the mean to the jammer, and (physics mean) the distance from theta to the jammer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/gp/floor_readings.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/log_distance_mean.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "active_jammer_localization/localization/mean_argmax.h"

namespace cli = active_jammer_localization::cli;
namespace gp = active_jammer_localization::gp;

namespace
{
int run(const std::vector<std::string>& args)
{
  namespace po = boost::program_options;
  std::string cells_path, jammer_text = "0,0";
  double floor_dbm = -110.0, L = 1.0;
  Eigen::Vector2d jammer(0.0, 0.0);
  int n = 100, trials = 10;
  cli::CommandLine cl("ajl_gp_floor_study --cells F.csv --floor -110 --jammer px,py --length-scale L [--n 100] "
                     "[--trials 10]",
                     "What the floor-reading treatments do to the GP fit (Markdown table on stdout).");
  cl.options().add_options()
      ("cells", po::value<std::string>(&cells_path)->value_name("F.csv"),
       "rows px,py,z,truth_dbm for every cell of F (scripts/bench_gp --dump DIR writes it; required)")
      ("floor", po::value<double>(&floor_dbm)->default_value(floor_dbm)->value_name("DBM")
                    ->notifier(cli::notNan("--floor")),
       "receiver floor [dBm]")
      ("jammer", po::value<std::string>(&jammer_text)->default_value(jammer_text)->value_name("PX,PY"),
       "jammer in normalised coordinates")
      ("length-scale", po::value<double>(&L)->default_value(L)->value_name("L")
                           ->notifier(cli::atLeast("--length-scale", 0.0)),
       "metres per normalised unit")
      ("n", po::value<int>(&n)->default_value(n)->value_name("N")->notifier(cli::atLeast("--n", 1)),
       "readings per trial")
      ("trials", po::value<int>(&trials)->default_value(trials)->value_name("N")
                     ->notifier(cli::atLeast("--trials", 1)),
       "trials (seeds 1000 + t)");
  po::variables_map vm;
  if (!cl.parse(args, std::cout, vm))
    return cli::kExitOk;
  if (cells_path.empty())
    throw cli::UsageError("--cells is required");
  const std::vector<double> j = cli::parseNumberList("--jammer", jammer_text);
  if (j.size() != 2)
    throw cli::UsageError("--jammer: expected px,py, got '" + jammer_text + "'");
  jammer << j[0], j[1];
  std::ifstream in(cells_path);
  if (!in)
    throw std::runtime_error(cells_path + ": cannot read");
  std::vector<std::array<double, 4>> rows;
  std::string line;
  while (std::getline(in, line))
  {
    std::array<double, 4> r{};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &r[0], &r[1], &r[2], &r[3]) == 4)
    {
      rows.push_back(r);
    }
  }
  if (rows.empty())
    throw std::runtime_error("no cells in " + cells_path);
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd F(m, 3);
  Eigen::VectorXd truth(m);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    F.row(i) << rows[i][0], rows[i][1], rows[i][2];
    truth(i) = rows[i][3];
  }
  const Eigen::Array<bool, Eigen::Dynamic, 1> above = truth.array() > floor_dbm + 0.01;

  const char* names[] = {"equal noise", "floor noise x10", "floor noise x100", "floor readings dropped",
                         "physics mean + floor x10"};
  const int variants = 5;
  std::vector<std::vector<double>> rmse(variants), rmse_above(variants), argmax_err(variants), theta_err(variants);
  for (int t = 0; t < trials; ++t)
  {
    std::mt19937 rng(1000 + t);
    std::uniform_int_distribution<Eigen::Index> pick(0, m - 1);
    std::normal_distribution<double> noise(0.0, std::sqrt(2.5));
    Eigen::MatrixXd X(n, 3);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Index c = pick(rng);
      X.row(i) = F.row(c);
      y(i) = truth(c) + noise(rng);
    }
    const auto floor_mask = gp::floorMask(y, floor_dbm);
    for (int v = 0; v < variants; ++v)
    {
      gp::FloorNoiseParams fnp;
      fnp.noise_factor = v == 2 ? 100.0 : 10.0;
      Eigen::MatrixXd Xv = X;
      Eigen::VectorXd yv = y, w = Eigen::VectorXd::Ones(n);
      if (v == 1 || v == 2 || v == 4)
      {
        w = gp::floorNoiseScale(y, floor_dbm, fnp);
      }
      if (v == 3)
      {
        const int keep = static_cast<int>((!floor_mask).count());
        Xv.resize(keep, 3);
        yv.resize(keep);
        w = Eigen::VectorXd::Ones(keep);
        for (int i = 0, k = 0; i < n; ++i)
        {
          if (!floor_mask(i))
          {
            Xv.row(k) = X.row(i);
            yv(k++) = y(i);
          }
        }
      }
      gp::MeanFunctionPtr mean;
      if (v == 4)
      {
        gp::LogDistanceMean::Params p;
        p.length_scale_m = L;
        auto ld = std::make_unique<gp::LogDistanceMean>(p);
        ld->setCandidatePoints(F);
        mean = std::move(ld);
      }
      gp::GpRegressor model(nullptr, std::move(mean));
      model.fit(Xv, yv, w);
      gp::FitParams fp;
      fp.seed = static_cast<unsigned>(t + 1);
      gp::HyperparameterFitter(fp).fit(model);
      const Eigen::VectorXd mu = model.predictMean(F);
      const Eigen::ArrayXd err = (mu - truth).array();
      rmse[v].push_back(std::sqrt(err.square().mean()));
      rmse_above[v].push_back(std::sqrt(above.select(err.square(), 0.0).sum() / std::max<long>(1, above.count())));
      const int k = active_jammer_localization::localization::meanArgmax(mu);  // the SME estimate's argmax
      argmax_err[v].push_back(L * (F.row(k).head<2>().transpose() - jammer).norm());
      if (model.theta())
      {
        theta_err[v].push_back(L * (*model.theta() - jammer).norm());
      }
    }
  }
  auto median = [](std::vector<double> x) {
    if (x.empty())
    {
      return std::nan("");
    }
    std::sort(x.begin(), x.end());
    return x[x.size() / 2];
  };
  std::printf("floor study: |F| = %ld, %.1f %% of F at the floor, n = %d readings, %d trials (medians)\n",
              static_cast<long>(m), 100.0 * (1.0 - above.cast<double>().mean()), n, trials);
  std::printf("| variant | RMSE over F [dB] | RMSE above floor [dB] | argmax(mean) to jammer [m] | theta to jammer [m] |\n");
  std::printf("|---|---|---|---|---|\n");
  for (int v = 0; v < variants; ++v)
  {
    std::printf("| %s | %.2f | %.2f | %.1f | %s |\n", names[v], median(rmse[v]), median(rmse_above[v]),
                median(argmax_err[v]), theta_err[v].empty() ? "-" : std::to_string(median(theta_err[v])).c_str());
  }
  return cli::kExitOk;
}
}  // namespace

int main(int argc, char** argv)
{
  return cli::run("ajl_gp_floor_study", std::cerr, [&] { return run(cli::arguments(argc, argv)); });
}
