// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "active_jammer_localization/field/propagation_model.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
// Closed-form Friis received power, written independently of the model: Pr = Pt + 20 log10(lambda / (4 pi d)).
double friisDbm(double pt_dbm, double f_hz, double d)
{
  const double lambda = 299792458.0 / f_hz;
  return pt_dbm + 20.0 * std::log10(lambda / (4.0 * M_PI * d));
}

field::PropagationParams txAt(double x, double y, double z)
{
  field::PropagationParams p;
  p.tx_position = {x, y, z};
  p.tx_power_dbm = 30.0;
  p.frequency_hz = 1575.42e6;
  return p;
}

// Occupied box [x0,x1] x [y0,y1] x [0,z1] in a tree of the given voxel size.
void addBox(octomap::OcTree& t, double x0, double x1, double y0, double y1, double z1)
{
  const double r = t.getResolution();
  for (double x = x0 + r / 2; x < x1; x += r)
    for (double y = y0 + r / 2; y < y1; y += r)
      for (double z = r / 2; z < z1; z += r)
        t.updateNode(octomap::point3d(x, y, z), true);
}
}  // namespace

TEST(PropagationModel, FreeSpaceMatchesFriis)
{
  const field::PropagationModel m(txAt(0, 0, 3), nullptr);
  for (double d : {1.0, 2.5, 10.0, 123.0, 800.0})
  {
    EXPECT_NEAR(m.rss({d, 0.0, 3.0}), friisDbm(30.0, 1575.42e6, d), 1e-9) << d;
    EXPECT_NEAR(m.freeSpaceLossDb(d), 30.0 - friisDbm(30.0, 1575.42e6, d), 1e-9);
  }
  // At GPS L1 the free-space loss at 1 m is 36.39 dB (lambda = 0.1903 m).
  EXPECT_NEAR(m.freeSpaceLossDb(1.0), 36.39, 0.01);
  // Inside d0 the loss stays at its d0 value.
  EXPECT_NEAR(m.rss({0.3, 0.0, 3.0}), friisDbm(30.0, 1575.42e6, 1.0), 1e-9);
}

TEST(PropagationModel, ExponentSetsTheSlope)
{
  field::PropagationParams p = txAt(0, 0, 0);
  p.path_loss_exponent = 3.5;
  p.reference_distance_m = 2.0;
  const field::PropagationModel m(p, nullptr);
  EXPECT_NEAR(m.rss({2.0, 0, 0}), friisDbm(30.0, p.frequency_hz, 2.0), 1e-9);  // free space at d0
  EXPECT_NEAR(m.rss({20.0, 0, 0}) - m.rss({200.0, 0, 0}), 35.0, 1e-9);        // 10 gamma per decade
}

TEST(PropagationModel, WallLowersTheReadingByTheConfiguredLoss)
{
  auto tree = std::make_shared<octomap::OcTree>(0.5);
  addBox(*tree, 10.0, 11.0, -20.0, 20.0, 20.0);  // a 1 m thick, 20 m high wall at x = 10..11
  field::PropagationParams p = txAt(0, 0, 3);
  p.wall_loss_db = 13.0;
  const field::PropagationModel open(p, nullptr);
  const field::PropagationModel walled(p, tree);
  const std::array<double, 3> behind{30.0, 2.0, 1.5}, before{8.0, 2.0, 1.5}, beside{5.0, 30.0, 1.5};
  EXPECT_EQ(walled.wallCount(p.tx_position, behind), 1);
  EXPECT_NEAR(walled.rss(behind), open.rss(behind) - 13.0, 1e-9);
  EXPECT_EQ(walled.wallCount(p.tx_position, before), 0);
  EXPECT_NEAR(walled.rss(before), open.rss(before), 1e-9);
  // A receiver the ray reaches without meeting x = 10 sees the jammer.
  EXPECT_EQ(walled.wallCount(p.tx_position, beside), 0);
  EXPECT_NEAR(walled.rss(beside), open.rss(beside), 1e-9);
  // Over the top: a receiver high above the wall sees the jammer.
  EXPECT_EQ(walled.wallCount({0, 0, 40}, {30.0, 2.0, 40}), 0);
}

TEST(PropagationModel, EachObstacleCountsOnceUpToMaxWalls)
{
  auto tree = std::make_shared<octomap::OcTree>(0.5);
  addBox(*tree, 10.0, 11.0, -20.0, 20.0, 20.0);
  addBox(*tree, 20.0, 30.0, -20.0, 20.0, 20.0);  // a 10 m thick building is still one obstacle
  addBox(*tree, 40.0, 40.5, -20.0, 20.0, 20.0);
  field::PropagationParams p = txAt(0, 0, 3);
  p.wall_loss_db = 10.0;
  p.max_walls = 2;
  const field::PropagationModel open(p, nullptr);
  const field::PropagationModel walled(p, tree);
  EXPECT_EQ(walled.wallCount(p.tx_position, {35.0, 0.0, 1.5}), 2);
  EXPECT_EQ(walled.wallCount(p.tx_position, {50.0, 0.0, 1.5}), 3);
  EXPECT_NEAR(walled.rss({50.0, 0.0, 1.5}), open.rss({50.0, 0.0, 1.5}) - 20.0, 1e-9);  // capped at 2 walls
}

TEST(PropagationModel, MakeFieldOnAGrid)
{
  world::GridGeometry g;
  g.resolution = 2.0;
  g.origin_x = -20.0;
  g.origin_y = -20.0;
  g.nx = 20;
  g.ny = 20;
  std::vector<std::uint8_t> obstacle(g.cellCount(), 0);
  obstacle[g.linear({15, 10})] = 1;
  field::PropagationParams p = txAt(5.0, -7.0, 3.0);
  const field::PropagationModel m(p, nullptr);
  const field::FieldMap f = m.makeField(g, obstacle, 0.0, -60.0);
  EXPECT_TRUE(std::isnan(f.values()[g.linear({15, 10})]));
  EXPECT_EQ(f.argmax(world::FeasibleSet(g, obstacle)), g.cellAt(5.0, -7.0));
  const world::Cell c{0, 19};
  const double d = std::hypot(std::hypot(g.centerX(c.i) - 5.0, g.centerY(c.j) + 7.0), 1.5);
  EXPECT_NEAR(f.rss(c), std::max(friisDbm(30.0, p.frequency_hz, d), -60.0), 1e-9);
  // Far cells are raised to the floor.
  for (double v : f.values())
  {
    if (!std::isnan(v))
    {
      EXPECT_GE(v, -60.0);
    }
  }
  EXPECT_THROW(m.makeField(g, std::vector<std::uint8_t>(3, 0), 0.0), std::invalid_argument);
}

TEST(PropagationModel, RejectsBadParameters)
{
  field::PropagationParams p;
  p.frequency_hz = 0.0;
  EXPECT_THROW(field::PropagationModel(p, nullptr), std::invalid_argument);
  p = field::PropagationParams();
  p.path_loss_exponent = -1.0;
  EXPECT_THROW(field::PropagationModel(p, nullptr), std::invalid_argument);
  p = field::PropagationParams();
  p.wall_loss_db = -3.0;
  EXPECT_THROW(field::PropagationModel(p, nullptr), std::invalid_argument);
}
