// SPDX-License-Identifier: BSD-3-Clause
// Shared fixtures of the planning tests: random obstacle grids and an independent brute-force Dijkstra.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_PLANNING_TEST_UTILS_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_PLANNING_TEST_UTILS_H

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/world/feasible_set.h"

namespace ajl_test
{
namespace world = active_jammer_localization::world;

struct RandomGrid
{
  world::GridGeometry geometry;
  std::vector<std::uint8_t> obstacle;
  world::FeasibleSet feasible;
  Eigen::VectorXd acquisition;  // raw values over F
};

/** A grid with i.i.d. obstacle cells and a raw random acquisition (arbitrary offset and scale). */
inline RandomGrid makeRandomGrid(std::mt19937& rng, int nx, int ny, double obstacle_p, double resolution = 2.0)
{
  RandomGrid g;
  g.geometry.nx = nx;
  g.geometry.ny = ny;
  g.geometry.resolution = resolution;
  g.geometry.origin_x = -13.0;
  g.geometry.origin_y = 7.0;
  std::bernoulli_distribution obst(obstacle_p);
  g.obstacle.resize(g.geometry.cellCount());
  for (auto& o : g.obstacle)
    o = obst(rng) ? 1 : 0;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  std::uniform_real_distribution<double> u(-40.0, 25.0);
  g.acquisition.resize(static_cast<Eigen::Index>(g.feasible.size()));
  for (Eigen::Index k = 0; k < g.acquisition.size(); ++k)
    g.acquisition[k] = u(rng);
  return g;
}

/** Min-max normalisation written independently of the library. */
inline Eigen::VectorXd normalise(const Eigen::VectorXd& a)
{
  const double lo = a.minCoeff();
  const double hi = a.maxCoeff();
  if (!(hi > lo))
    return Eigen::VectorXd::Zero(a.size());
  return (a.array() - lo) / (hi - lo);
}

/**
 * O(n^2) Dijkstra (linear scan for the minimum, no heap, no heuristic) over F with the paper's edge cost
 * c = (lambda_len - lambda_info * (a(x) + a(x')) / 2) * |x - x'| [m], steps checked with world::stepAllowed.
 * Returns the cost to every F cell (infinity when unreachable).
 */
inline std::vector<double> bruteForceDijkstra(const RandomGrid& g, int start, double lambda_len, double lambda_info,
                                              int connectivity = 8)
{
  const Eigen::VectorXd a = normalise(g.acquisition);
  const int n = static_cast<int>(g.feasible.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<char> done(n, 0);
  dist[start] = 0.0;
  for (int iter = 0; iter < n; ++iter)
  {
    int u = -1;
    for (int k = 0; k < n; ++k)
      if (!done[k] && dist[k] < inf && (u < 0 || dist[k] < dist[u]))
        u = k;
    if (u < 0)
      break;
    done[u] = 1;
    const world::Cell cu = g.feasible.cell(u);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
      {
        if ((di == 0 && dj == 0) || (connectivity == 4 && di != 0 && dj != 0))
          continue;
        const world::Cell cv{cu.i + di, cu.j + dj};
        const int v = g.feasible.indexOf(cv);
        if (v < 0 || !world::stepAllowed(g.geometry, g.obstacle, cu, cv))
          continue;
        const double len = std::sqrt(double(di * di + dj * dj)) * g.geometry.resolution;
        const double c = (lambda_len - lambda_info * 0.5 * (a[u] + a[v])) * len;
        if (dist[u] + c < dist[v])
          dist[v] = dist[u] + c;
      }
  }
  return dist;
}

/** Open grid (no obstacles) of nx x ny cells. */
inline RandomGrid makeOpenGrid(int nx, int ny, double resolution = 2.0)
{
  RandomGrid g;
  g.geometry.nx = nx;
  g.geometry.ny = ny;
  g.geometry.resolution = resolution;
  g.obstacle.assign(g.geometry.cellCount(), 0);
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  g.acquisition = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(g.feasible.size()));
  return g;
}

}  // namespace ajl_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_PLANNING_TEST_UTILS_H
