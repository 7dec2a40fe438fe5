// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/height_feature.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace world
{
namespace
{
std::vector<double> neighbourhoodMax(const GridGeometry& g, const std::vector<float>& h, double radius_m)
{
  // Disc of cell offsets whose centres lie within the radius; O(cells * disc), fine up to ~50 m at 2 m.
  // Offsets past the grid never reach a cell: clamped, so tiny cells cannot make a disc of 10^8 offsets.
  const int r = static_cast<int>(
      std::min(std::floor(radius_m / g.resolution + 1e-9), static_cast<double>(std::max(g.nx, g.ny))));
  std::vector<std::pair<int, int>> disc;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if ((di * di + dj * dj) * g.resolution * g.resolution <= radius_m * radius_m + 1e-9)
        disc.emplace_back(di, dj);
  // Rows of the disc as [di_min, di_max] spans, so each row is one contiguous scan.
  std::vector<std::pair<int, int>> spans(2 * r + 1, {0, -1});
  for (const auto& o : disc)
  {
    auto& s = spans[o.second + r];
    if (s.first > s.second)
      s = {o.first, o.first};
    s.first = std::min(s.first, o.first);
    s.second = std::max(s.second, o.first);
  }
  std::vector<double> out(g.cellCount(), 0.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
    {
      float best = 0.0f;
      for (int dj = -r; dj <= r; ++dj)
      {
        const int jj = j + dj;
        if (jj < 0 || jj >= g.ny)
          continue;
        const auto& s = spans[dj + r];
        const int a = std::max(0, i + s.first), b = std::min(g.nx - 1, i + s.second);
        const float* row = h.data() + static_cast<std::size_t>(jj) * g.nx;
        for (int ii = a; ii <= b; ++ii)
          best = std::max(best, row[ii]);
      }
      out[static_cast<std::size_t>(j) * g.nx + i] = best;
    }
  return out;
}

std::vector<double> blurred(const GridGeometry& g, const std::vector<float>& h, double radius_m)
{
  const double sigma = 0.5 * radius_m / g.resolution;  // [cells]
  std::vector<double> src(h.begin(), h.end());
  if (sigma <= 0.0)
    return src;
  const int half = static_cast<int>(std::min(std::ceil(3.0 * sigma), static_cast<double>(std::max(g.nx, g.ny))));
  std::vector<double> w(2 * half + 1);
  for (int k = -half; k <= half; ++k)
    w[k + half] = std::exp(-0.5 * k * k / (sigma * sigma));
  // Separable pass; weights renormalised at the border so edge cells are not pulled towards 0.
  auto pass = [&](const std::vector<double>& in, bool along_x) {
    std::vector<double> out(in.size(), 0.0);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
      {
        double s = 0.0, ws = 0.0;
        for (int k = -half; k <= half; ++k)
        {
          const int ii = along_x ? i + k : i, jj = along_x ? j : j + k;
          if (ii < 0 || jj < 0 || ii >= g.nx || jj >= g.ny)
            continue;
          s += w[k + half] * in[static_cast<std::size_t>(jj) * g.nx + ii];
          ws += w[k + half];
        }
        out[static_cast<std::size_t>(j) * g.nx + i] = s / ws;
      }
    return out;
  };
  return pass(pass(src, true), false);
}
}  // namespace

std::vector<double> heightFeatureRaster(const GridGeometry& geometry, const std::vector<float>& heights,
                                        HeightFeature kind, double radius_m)
{
  if (heights.size() != geometry.cellCount())
    throw std::invalid_argument("heightFeatureRaster: " + std::to_string(heights.size()) + " heights for " +
                                std::to_string(geometry.cellCount()) + " cells");
  if (!(radius_m >= 0.0))
    throw std::invalid_argument("heightFeatureRaster: radius must be >= 0, got " + std::to_string(radius_m));
  switch (kind)
  {
    case HeightFeature::NeighbourhoodMax:
      return neighbourhoodMax(geometry, heights, radius_m);
    case HeightFeature::Blurred:
      return blurred(geometry, heights, radius_m);
    case HeightFeature::Literal:
      break;
  }
  return std::vector<double>(heights.begin(), heights.end());
}

}  // namespace world
}  // namespace active_jammer_localization
