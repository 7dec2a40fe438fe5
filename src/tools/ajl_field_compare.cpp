// SPDX-License-Identifier: BSD-3-Clause
// ajl_field_compare: the built-in propagation model (log-distance + wall loss through the OctoMap) against a
// scenario's ray-traced field.csv. Prints, per scenario, RMSE [dB] over F (both fields at the floor where
// weaker), RMSE over the ray-traced lit cells, the distance between the two argmax cells over F, and the
// best (gamma, wall loss) of a small grid search. ROS-free; runs without a master.
//
//   ajl_field_compare [--gamma G] [--wall-loss DB] [--max-walls N] [--no-fit] DIR [DIR ...]   (--help for more)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/propagation_model.h"
#include "active_jammer_localization/world/world_model.h"

namespace cli = active_jammer_localization::cli;
namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
struct Stats
{
  double rmse_f = 0.0;     // over F, both clamped at the floor [dB]
  double rmse_lit = 0.0;   // over F cells where the ray-traced field is above the floor [dB]
  double bias_lit = 0.0;   // mean (model - ray traced) over the lit cells [dB]
  double argmax_m = 0.0;   // distance between the two argmax cells over F [m]
  double floor_share = 0;  // share of F at the floor in the model
};

struct CellGeometry
{
  world::Cell cell;
  double distance = 0.0;
  int walls = 0;
};

Stats compare(const world::WorldModel& w, const field::FieldMap& truth, const std::vector<CellGeometry>& cells,
              const field::PropagationParams& p)
{
  const field::PropagationModel m(p, nullptr);  // walls are precomputed in cells
  const double floor = w.scenario().measurement.floor_dbm.value_or(-std::numeric_limits<double>::infinity());
  Stats s;
  double se = 0.0, se_lit = 0.0, sum_lit = 0.0, best_m = -1e300, best_t = -1e300;
  std::size_t n_lit = 0, n_floor = 0;
  world::Cell am, at;
  for (const CellGeometry& c : cells)
  {
    const double model = std::max(m.rssFromGeometry(c.distance, c.walls), floor);
    const double t = truth.rss(c.cell);
    se += (model - t) * (model - t);
    if (t > floor)
    {
      se_lit += (model - t) * (model - t);
      sum_lit += model - t;
      ++n_lit;
    }
    n_floor += model <= floor;
    if (model > best_m)
    {
      best_m = model;
      am = c.cell;
    }
    if (t > best_t)
    {
      best_t = t;
      at = c.cell;
    }
  }
  const world::GridGeometry& g = w.geometry();
  s.rmse_f = std::sqrt(se / cells.size());
  s.rmse_lit = n_lit ? std::sqrt(se_lit / n_lit) : 0.0;
  s.bias_lit = n_lit ? sum_lit / n_lit : 0.0;
  s.argmax_m = std::hypot(g.centerX(am.i) - g.centerX(at.i), g.centerY(am.j) - g.centerY(at.j));
  s.floor_share = static_cast<double>(n_floor) / cells.size();
  return s;
}

int run(const std::vector<std::string>& args)
{
  namespace po = boost::program_options;
  const field::PropagationParams defaults;
  double gamma = defaults.path_loss_exponent, wall_loss = defaults.wall_loss_db;
  int max_walls = defaults.max_walls;
  std::vector<std::string> dirs;
  cli::CommandLine cl("ajl_field_compare [options] DIR [DIR ...]",
                     "The built-in propagation model against each scenario's ray-traced field.csv (Markdown table "
                     "on stdout).");
  cl.options().add_options()
      ("gamma", po::value<double>(&gamma)->default_value(gamma)->value_name("G")
                    ->notifier(cli::atLeast("--gamma", 0.0)),
       "path-loss exponent of the default row")
      ("wall-loss", po::value<double>(&wall_loss)->default_value(wall_loss)->value_name("DB")
                        ->notifier(cli::atLeast("--wall-loss", 0.0)),
       "loss per obstacle crossed [dB]")
      ("max-walls", po::value<int>(&max_walls)->default_value(max_walls)->value_name("N")
                        ->notifier(cli::atLeast("--max-walls", 0)),
       "walls beyond this add no further loss")
      ("no-fit", "skip the (gamma, wall loss) grid search");
  cl.positional("scenario", po::value<std::vector<std::string>>(&dirs));
  po::variables_map vm;
  if (!cl.parse(args, std::cout, vm))
    return cli::kExitOk;
  if (dirs.empty())
    throw cli::UsageError("no scenario directory given");
  const bool fit = vm.count("no-fit") == 0;
  std::printf("| scenario | model | RMSE over F [dB] | RMSE lit [dB] | bias lit [dB] | argmax distance [m] | "
              "model F at floor | ray-traced F at floor | ray cast [s] |\n|---|---|---|---|---|---|---|---|---|\n");
  int status = 0;
  for (const std::string& dir : dirs)
  {
    try
    {
      const world::WorldModel w = world::WorldModel::load(dir);
      const field::GroundTruth ground_truth = field::GroundTruth::load(w);
      const field::FieldMap& truth = *ground_truth.field();
      field::PropagationParams p = field::PropagationParams::fromScenario(w.scenario(), ground_truth.firstJammer());
      p.path_loss_exponent = gamma;
      p.wall_loss_db = wall_loss;
      p.max_walls = max_walls;
      const field::PropagationModel model(p, w.octree());
      // Distances and wall counts once per cell of F; every parameter set below reuses them.
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<CellGeometry> cells;
      const world::GridGeometry& g = w.geometry();
      const double z = w.groundZ() + p.receiver_height_m;
      const auto& tx = p.tx_position;
      for (const world::Cell& c : w.feasibleSet().cells())
      {
        const std::array<double, 3> rx{g.centerX(c.i), g.centerY(c.j), z};
        CellGeometry cg;
        cg.cell = c;
        cg.distance = std::sqrt((rx[0] - tx[0]) * (rx[0] - tx[0]) + (rx[1] - tx[1]) * (rx[1] - tx[1]) +
                                (rx[2] - tx[2]) * (rx[2] - tx[2]));
        cg.walls = model.wallCount(tx, rx);
        cells.push_back(cg);
      }
      const double cast_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double floor = w.scenario().measurement.floor_dbm.value_or(-std::numeric_limits<double>::infinity());
      std::size_t truth_floor = 0;
      for (const CellGeometry& c : cells)
        truth_floor += truth.rss(c.cell) <= floor;
      const double truth_share = static_cast<double>(truth_floor) / cells.size();
      auto row = [&](const char* label, const field::PropagationParams& q) {
        const Stats s = compare(w, truth, cells, q);
        char name[96];
        std::snprintf(name, sizeof(name), "%s gamma %.2f, wall %.0f dB, max %d", label, q.path_loss_exponent,
                      q.wall_loss_db, q.max_walls);
        std::printf("| %s | %s | %.1f | %.1f | %+.1f | %.1f | %.0f %% | %.0f %% | %.1f |\n", w.scenario().name.c_str(),
                    name, s.rmse_f, s.rmse_lit, s.bias_lit, s.argmax_m, 100.0 * s.floor_share, 100.0 * truth_share,
                    cast_s);
        return s;
      };
      row("default", p);
      if (fit)
      {
        field::PropagationParams best = p;
        double best_rmse = std::numeric_limits<double>::infinity();
        for (double gm : {1.6, 2.0, 2.4, 2.8, 3.2, 3.6})
          for (double wl : {5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0})
          {
            field::PropagationParams q = p;
            q.path_loss_exponent = gm;
            q.wall_loss_db = wl;
            const double r = compare(w, truth, cells, q).rmse_f;
            if (r < best_rmse)
            {
              best_rmse = r;
              best = q;
            }
          }
        row("best fit", best);
      }
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "ajl_field_compare: %s: %s\n", dir.c_str(), e.what());
      status = cli::kExitFailure;
    }
  }
  return status;
}
}  // namespace

int main(int argc, char** argv)
{
  return cli::run("ajl_field_compare", std::cerr, [&] { return run(cli::arguments(argc, argv)); });
}
