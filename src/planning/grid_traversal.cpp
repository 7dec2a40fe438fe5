// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/grid_traversal.h"

#include <cmath>
#include <limits>

namespace active_jammer_localization
{
namespace planning
{
namespace
{
constexpr double kCornerTol = 1e-9;  // [cells]
}  // namespace

GridTraversal::GridTraversal(const world::GridGeometry& g, double x1, double y1, double x2, double y2)
{
  // Work in cell units.
  const double u1 = (x1 - g.origin_x) / g.resolution;
  const double v1 = (y1 - g.origin_y) / g.resolution;
  const double u2 = (x2 - g.origin_x) / g.resolution;
  const double v2 = (y2 - g.origin_y) / g.resolution;
  cell_ = world::Cell{static_cast<int>(std::floor(u1)), static_cast<int>(std::floor(v1))};
  end_ = world::Cell{static_cast<int>(std::floor(u2)), static_cast<int>(std::floor(v2))};
  const double du = u2 - u1;
  const double dv = v2 - v1;
  si_ = du > 0 ? 1 : (du < 0 ? -1 : 0);
  sj_ = dv > 0 ? 1 : (dv < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  t_max_u_ = si_ > 0 ? (cell_.i + 1 - u1) / du : (si_ < 0 ? (u1 - cell_.i) / -du : inf);
  t_max_v_ = sj_ > 0 ? (cell_.j + 1 - v1) / dv : (sj_ < 0 ? (v1 - cell_.j) / -dv : inf);
  t_delta_u_ = si_ != 0 ? 1.0 / std::abs(du) : inf;
  t_delta_v_ = sj_ != 0 ? 1.0 / std::abs(dv) : inf;
}

bool GridTraversal::done() const
{
  // The second test catches rounding: the end cell was not hit exactly and the next boundary lies past the end.
  return reachedEnd() || (t_max_u_ > 1.0 + kCornerTol && t_max_v_ > 1.0 + kCornerTol);
}

double GridTraversal::next()
{
  double t;
  diagonal_ = std::abs(t_max_u_ - t_max_v_) <= kCornerTol;
  if (diagonal_)
  {
    t = t_max_u_;
    cell_.i += si_;
    cell_.j += sj_;
    t_max_u_ += t_delta_u_;
    t_max_v_ += t_delta_v_;
  }
  else if (t_max_u_ < t_max_v_)
  {
    t = t_max_u_;
    cell_.i += si_;
    t_max_u_ += t_delta_u_;
  }
  else
  {
    t = t_max_v_;
    cell_.j += sj_;
    t_max_v_ += t_delta_v_;
  }
  return t;
}

}  // namespace planning
}  // namespace active_jammer_localization
