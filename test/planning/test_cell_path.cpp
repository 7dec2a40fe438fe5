// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "active_jammer_localization/planning/cell_path.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

namespace
{
og::PathGeometric pathThrough(const ob::SpaceInformationPtr& si, const std::vector<std::pair<double, double>>& xy)
{
  og::PathGeometric p(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (const auto& q : xy)
  {
    s[0] = q.first;
    s[1] = q.second;
    p.append(s.get());
  }
  return p;
}
}  // namespace

TEST(CellPath, CellCentrePathsComeBackUnchanged)
{
  std::mt19937 rng(2);
  const auto g = ajl_test::makeRandomGrid(rng, 20, 20, 0.2);
  const auto si = makeGridSpaceInformation(g.feasible);
  const GridStateSpace& space = *gridSpaceOf(si);
  const GridGraph& graph = *space.graph();
  // A random walk of allowed 8-neighbour steps (no revisits).
  IndexPath cells{0};
  std::vector<char> used(graph.size(), 0);
  used[0] = 1;
  for (int step = 0; step < 60; ++step)
  {
    std::vector<int> options;
    for (auto e = graph.neighbourBegin(cells.back()); e < graph.neighbourEnd(cells.back(), 8); ++e)
      if (!used[graph.neighbour(e)])
        options.push_back(graph.neighbour(e));
    if (options.empty())
      break;
    cells.push_back(options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)]);
    used[cells.back()] = 1;
  }
  ASSERT_GT(cells.size(), 10u);
  og::PathGeometric p(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (int k : cells)
  {
    space.setIndex(s.get(), k);
    p.append(s.get());
  }
  EXPECT_EQ(toCellPath(graph, p), cells);
}

TEST(CellPath, SlantedSegmentsBecomeGridStepsWithoutCornerCutting)
{
  // Open 10 x 10 grid of 1 m cells with one building at (3, 2).
  auto g = ajl_test::makeOpenGrid(10, 10, 1.0);
  g.obstacle[g.geometry.linear(world::Cell{3, 2})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const auto si = makeGridSpaceInformation(g.feasible);
  const GridGraph& graph = *gridSpaceOf(si)->graph();
  // Through the open part: a slope of 1/2 from (0.5, 5.5) to (8.5, 9.5).
  const og::PathGeometric open = pathThrough(si, {{0.5, 5.5}, {8.5, 9.5}});
  ASSERT_TRUE(open.check());
  const IndexPath cells = toCellPath(graph, open);
  EXPECT_TRUE(isCellPath(graph, cells));
  EXPECT_EQ(graph.cell(cells.front()), (world::Cell{0, 5}));
  EXPECT_EQ(graph.cell(cells.back()), (world::Cell{8, 9}));
  // Staircases became diagonals: 8 steps along x, 4 along y -> at most 8 moves (4 of them diagonal).
  EXPECT_EQ(cells.size() - 1, 8u);
  // Passing under the building's corner: the walk touches (3,1), (4,1), (4,2); the diagonal (3,1) -> (4,2) would cut
  // the corner of the building at (3,2), so the staircase stays.
  const og::PathGeometric near = pathThrough(si, {{2.5, 1.2}, {4.5, 2.2}});
  ASSERT_TRUE(near.check());
  const IndexPath by = toCellPath(graph, near);
  EXPECT_TRUE(isCellPath(graph, by));
  std::vector<world::Cell> got;
  for (int k : by)
    got.push_back(graph.cell(k));
  const std::vector<world::Cell> want{{2, 1}, {3, 1}, {4, 1}, {4, 2}};
  EXPECT_EQ(got, want);
}

TEST(CellPath, LoopsAreCutAndInvalidPathsRejected)
{
  const auto g = ajl_test::makeOpenGrid(8, 8, 1.0);
  const auto si = makeGridSpaceInformation(g.feasible);
  const GridGraph& graph = *gridSpaceOf(si)->graph();
  // Out along row 1 and back past the start, then up: the revisited cells are cut out.
  const og::PathGeometric loop = pathThrough(si, {{1.5, 1.5}, {4.5, 1.5}, {0.5, 1.5}, {0.5, 4.5}});
  const IndexPath cells = toCellPath(graph, loop);
  EXPECT_TRUE(isCellPath(graph, cells));
  std::vector<world::Cell> got;
  for (int k : cells)
    got.push_back(graph.cell(k));
  const std::vector<world::Cell> want{{1, 1}, {0, 1}, {0, 2}, {0, 3}, {0, 4}};
  EXPECT_EQ(got, want);

  auto w = ajl_test::makeOpenGrid(8, 8, 1.0);
  for (int j = 0; j < 7; ++j)
    w.obstacle[w.geometry.linear(world::Cell{4, j})] = 1;
  w.feasible = world::FeasibleSet(w.geometry, w.obstacle);
  const auto wsi = makeGridSpaceInformation(w.feasible);
  const og::PathGeometric through = pathThrough(wsi, {{1.5, 1.5}, {6.5, 1.5}});
  EXPECT_THROW(toCellPath(*gridSpaceOf(wsi)->graph(), through), std::invalid_argument);
  EXPECT_TRUE(toCellPath(graph, og::PathGeometric(si)).empty());
}

TEST(CellPath, IsCellPathChecksEveryStep)
{
  auto g = ajl_test::makeOpenGrid(3, 3, 1.0);
  g.obstacle[g.geometry.linear(world::Cell{1, 0})] = 1;
  g.feasible = world::FeasibleSet(g.geometry, g.obstacle);
  const GridGraph graph(g.feasible);
  const int a = graph.indexOf({0, 0}), b = graph.indexOf({0, 1}), c = graph.indexOf({1, 1}), d = graph.indexOf({2, 0});
  EXPECT_TRUE(isCellPath(graph, {a, b, c}));
  EXPECT_FALSE(isCellPath(graph, {a, c}));  // diagonal past the building at (1, 0)
  EXPECT_FALSE(isCellPath(graph, {c, d}));  // same corner from the other side
  EXPECT_FALSE(isCellPath(graph, {a, d}));  // not neighbours
  EXPECT_FALSE(isCellPath(graph, {a, 99}));
  EXPECT_TRUE(isCellPath(graph, {}));
}
