// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/field_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "active_jammer_localization/world/raster_csv.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace field
{
namespace
{
std::string cellText(const world::GridGeometry& g, std::size_t k)
{
  const world::Cell c = g.cellOfLinear(k);
  std::ostringstream s;
  s << "cell (" << c.i << ", " << c.j << ") at x=" << g.centerX(c.i) << " y=" << g.centerY(c.j);
  return s.str();
}

// Line of raster index k in the file (header and blank lines skipped, as the reader does); 0 if not found.
std::size_t dataLine(const std::string& path, std::size_t k)
{
  std::ifstream in(path);
  std::string line;
  std::size_t line_no = 0, data = 0;
  while (std::getline(in, line))
  {
    ++line_no;
    if (line_no == 1 || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    if (data++ == k)
      return line_no;
  }
  return 0;
}
}  // namespace

FieldMap::FieldMap(const world::GridGeometry& geometry, std::vector<std::uint8_t> obstacle,
                   std::vector<double> rss_dbm)
  : geometry_(geometry), obstacle_(std::move(obstacle)), values_(std::move(rss_dbm))
{
  const std::size_t n = geometry_.cellCount();
  if (geometry_.nx <= 0 || geometry_.ny <= 0 || !(geometry_.resolution > 0.0))
    throw std::invalid_argument("FieldMap: grid needs nx, ny and resolution > 0");
  if (obstacle_.size() != n || values_.size() != n)
  {
    std::ostringstream s;
    s << "FieldMap: grid has " << n << " cells but the obstacle mask has " << obstacle_.size()
      << " and the field " << values_.size() << " entries";
    throw std::invalid_argument(s.str());
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (obstacle_[k] != 0)
      values_[k] = std::numeric_limits<double>::quiet_NaN();  // the format keeps obstacles NaN
    else if (!std::isfinite(values_[k]))
      throw std::invalid_argument("FieldMap: non-finite value in free " + cellText(geometry_, k));
  }
}

FieldMap FieldMap::load(const std::string& path, const world::GridGeometry& geometry,
                        const std::vector<std::uint8_t>& obstacle, NanInFree nan_in_free,
                        std::optional<double> floor_dbm)
{
  if (obstacle.size() != geometry.cellCount())
    throw std::invalid_argument("FieldMap::load(" + path + "): obstacle mask size does not match the grid");
  std::vector<double> v = world::readRasterCsv(path, geometry, "rss_dbm", true);
  double fill = std::numeric_limits<double>::quiet_NaN();
  if (nan_in_free == NanInFree::kFloor)
  {
    // A free cell no ray reached reads as the floor; without a floor, as the weakest value in the file.
    double lowest = std::numeric_limits<double>::infinity();
    for (double x : v)
      if (std::isfinite(x))
        lowest = std::min(lowest, x);
    fill = floor_dbm ? *floor_dbm : lowest;
    if (!std::isfinite(fill))
      throw world::ScenarioError(path + ": no finite value in the field");
  }
  std::size_t filled = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    if (obstacle[k] == 0 && !std::isfinite(v[k]) && nan_in_free == NanInFree::kFloor)
    {
      v[k] = fill;
      ++filled;
    }
    else if (obstacle[k] == 0 && !std::isfinite(v[k]))
    {
      throw world::ScenarioError(path + ":" + std::to_string(dataLine(path, k)) + ": rss_dbm is '" +
                                 std::to_string(v[k]) +
                                 "' in free " + cellText(geometry, k) +
                                 " (NaN is allowed only inside obstacles; unreached cells hold the floor)");
    }
  }
  FieldMap f(geometry, obstacle, std::move(v));
  f.filled_cells_ = filled;
  return f;
}

void FieldMap::save(const std::string& path) const
{
  world::writeRasterCsv(path, geometry_, "rss_dbm", values_);
}

double FieldMap::rss(const world::Cell& c) const
{
  if (!geometry_.contains(c))
  {
    std::ostringstream s;
    s << "FieldMap::rss: cell (" << c.i << ", " << c.j << ") is off the " << geometry_.nx << " x " << geometry_.ny
      << " grid";
    throw std::out_of_range(s.str());
  }
  const std::size_t k = geometry_.linear(c);
  if (obstacle_[k] != 0)
    throw std::invalid_argument("FieldMap::rss: " + cellText(geometry_, k) + " is inside an obstacle");
  return values_[k];
}

double FieldMap::rssAt(double x, double y) const
{
  if (!std::isfinite(x) || !std::isfinite(y))
    throw std::out_of_range("FieldMap::rssAt: position is not finite");
  const world::Cell c = geometry_.cellAt(x, y);
  if (!geometry_.contains(c))
  {
    std::ostringstream s;
    s << "FieldMap::rssAt: (" << x << ", " << y << ") is off the map [" << geometry_.origin_x << ", "
      << geometry_.origin_x + geometry_.width() << "] x [" << geometry_.origin_y << ", "
      << geometry_.origin_y + geometry_.height() << "]";
    throw std::out_of_range(s.str());
  }
  return rss(c);
}

world::Cell FieldMap::argmax(const world::FeasibleSet& feasible) const
{
  if (feasible.empty())
    throw std::invalid_argument("FieldMap::argmax: the feasible set is empty");
  const world::GridGeometry& g = feasible.geometry();
  if (g.nx != geometry_.nx || g.ny != geometry_.ny)
    throw std::invalid_argument("FieldMap::argmax: feasible set is on a different grid");
  std::size_t best = 0;
  for (std::size_t k = 1; k < feasible.size(); ++k)
    if (rss(feasible.cell(k)) > rss(feasible.cell(best)))
      best = k;
  return feasible.cell(best);
}

}  // namespace field
}  // namespace active_jammer_localization
