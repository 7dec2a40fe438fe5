// SPDX-License-Identifier: BSD-3-Clause
// Open grids and free-space jammer fields for the tests of the peak finder and the source scan.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_OPEN_FIELD_FIXTURES_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_OPEN_FIELD_FIXTURES_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/localization/peak_finder.h"
#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace ajl_localization_test
{
namespace world = active_jammer_localization::world;
using active_jammer_localization::localization::PeakReading;

constexpr double kFloor = -110.0;

/** An open grid (no obstacle): F = every cell, F index = raster index. */
struct OpenGrid
{
  world::GridGeometry g;
  world::FeasibleSet F;
  OpenGrid(int nx, int ny)
  {
    g.resolution = 2.0;
    g.nx = nx;
    g.ny = ny;
    F = world::FeasibleSet(g, std::vector<std::uint8_t>(g.cellCount(), 0));
  }
  double x(int k) const { return g.centerX(F.cell(static_cast<std::size_t>(k)).i); }
  double y(int k) const { return g.centerY(F.cell(static_cast<std::size_t>(k)).j); }
  int at(double px, double py) const { return F.indexOf(g.cellAt(px, py)); }
};

struct Source
{
  double x, y;
  double peak_dbm;  // at 1 m, the value of the source's own cell
};

/** Free-space sources summed in linear power, then the floor: the shape of a jammer field without buildings. */
inline Eigen::VectorXd field(const OpenGrid& w, const std::vector<Source>& sources)
{
  Eigen::VectorXd f(static_cast<Eigen::Index>(w.F.size()));
  for (Eigen::Index k = 0; k < f.size(); ++k)
  {
    double mw = 0.0;
    for (const Source& s : sources)
    {
      const double d = std::max(std::hypot(w.x(static_cast<int>(k)) - s.x, w.y(static_cast<int>(k)) - s.y), 1.0);
      mw += std::pow(10.0, (s.peak_dbm - 20.0 * std::log10(d)) / 10.0);
    }
    f[k] = std::max(10.0 * std::log10(std::max(mw, 1e-300)), kFloor);
  }
  return f;
}

/** Readings of the field at every `step`-th cell, plus the given extra cells. */
inline std::vector<PeakReading> readingsOf(const OpenGrid& w, const Eigen::VectorXd& f, int step,
                                    const std::vector<int>& extra)
{
  std::vector<PeakReading> r;
  for (int k = 0; k < static_cast<int>(w.F.size()); k += step)
    r.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), f[k]});
  for (int k : extra)
    r.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), f[k]});
  return r;
}

inline Eigen::VectorXd uniformVariance(const OpenGrid& w, double v)
{
  return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(w.F.size()), v);
}
}  // namespace ajl_localization_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_OPEN_FIELD_FIXTURES_H
