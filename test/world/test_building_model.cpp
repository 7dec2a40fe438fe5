// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>

#include "active_jammer_localization/world/building_model.h"
#include "active_jammer_localization/world/scenario.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;
using ajl_test::Box;
using ajl_test::TempDir;

namespace
{
/** Fill a box with occupied voxels of the tree (voxel centres inside the box). */
void addBox(octomap::OcTree& tree, const Box& b)
{
  const double r = tree.getResolution();
  for (double x = b.x0 + r / 2; x < b.x1; x += r)
    for (double y = b.y0 + r / 2; y < b.y1; y += r)
      for (double z = b.z0 + r / 2; z < b.z1; z += r)
        tree.updateNode(x, y, z, true);
}
}  // namespace

TEST(BuildingModel, ProjectionOfKnownBoxesGivesExactlyTheirCells)
{
  // 10 x 8 cells of 2 m; box A covers cells i=1..2, j=1..3 (x 2..6, y 2..8), 12 m high; box B one cell, 4 m.
  const auto g = ajl_test::grid(10, 8);
  octomap::OcTree tree(1.0);
  addBox(tree, {2, 2, 6, 8, 0, 12});
  addBox(tree, {14, 10, 16, 12, 0, 4});
  const auto h = world::projectOctomap(tree, g, 0.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
    {
      const bool in_a = i >= 1 && i <= 2 && j >= 1 && j <= 3;
      const bool in_b = i == 7 && j == 5;
      const float expected = in_a ? 12.0f : (in_b ? 4.0f : 0.0f);
      EXPECT_FLOAT_EQ(h[g.linear({i, j})], expected) << "cell " << i << "," << j;
    }
}

TEST(BuildingModel, PartlyCoveredCellsFollowTheCoverShare)
{
  // 1 m voxels, 2 m cells: 4 columns per cell. Cell (1,1) gets 1 column, cell (3,1) 2 columns, cell (1,3) 3.
  const auto g = ajl_test::grid(5, 5);
  octomap::OcTree tree(1.0);
  addBox(tree, {2, 2, 3, 3, 0, 6});
  addBox(tree, {6, 2, 7, 4, 0, 6});
  addBox(tree, {2, 6, 4, 7, 0, 6});
  addBox(tree, {2, 7, 3, 8, 0, 6});
  const auto at = [&](const std::vector<float>& h, int i, int j) { return h[g.linear({i, j})]; };
  const auto any = world::projectOctomap(tree, g, 0.0, 1e-6);
  const auto half = world::projectOctomap(tree, g, 0.0, 0.5);
  const auto most = world::projectOctomap(tree, g, 0.0, 0.75);
  EXPECT_FLOAT_EQ(at(any, 1, 1), 6.0f);
  EXPECT_FLOAT_EQ(at(half, 1, 1), 0.0f);
  EXPECT_FLOAT_EQ(at(half, 3, 1), 6.0f);
  EXPECT_FLOAT_EQ(at(most, 3, 1), 0.0f);
  EXPECT_FLOAT_EQ(at(most, 1, 3), 6.0f);
  EXPECT_FLOAT_EQ(at(any, 0, 0), 0.0f);
}

TEST(BuildingModel, ProjectionHonoursGroundAndIgnoresFreeVoxels)
{
  const auto g = ajl_test::grid(4, 4);
  octomap::OcTree tree(1.0);
  addBox(tree, {0, 0, 2, 2, 100, 110});      // on a 100 m plateau
  tree.updateNode(5.5, 5.5, 103.5, false);  // a free voxel must not count
  const auto h = world::projectOctomap(tree, g, 100.0);
  EXPECT_FLOAT_EQ(h[g.linear({0, 0})], 10.0f);
  EXPECT_FLOAT_EQ(h[g.linear({2, 2})], 0.0f);
  EXPECT_DOUBLE_EQ(world::lowestOccupiedZ(tree), 100.0);
}

TEST(BuildingModel, MeshColumnsMatchBoxRoofs)
{
  TempDir d;
  const auto g = ajl_test::grid(6, 6);
  ajl_test::writeBoxMesh(d.file("b.ply"), {{2, 2, 6, 4, 0, 9}}, false);
  double min_z = -1;
  const auto c = world::columnsFromMesh(d.file("b.ply"), g, 1.0, min_z);
  EXPECT_DOUBLE_EQ(min_z, 0.0);
  ASSERT_EQ(c.nx, 12);
  ASSERT_EQ(c.ny, 12);
  int roof = 0;
  for (int j = 0; j < c.ny; ++j)
    for (int i = 0; i < c.nx; ++i)
    {
      const float t = c.top[j * c.nx + i];
      const bool inside = c.centerX(i) > 2 && c.centerX(i) < 6 && c.centerY(j) > 2 && c.centerY(j) < 4;
      EXPECT_EQ(inside, !std::isnan(t)) << i << "," << j;
      if (inside)
      {
        EXPECT_FLOAT_EQ(t, 9.0f);
        ++roof;
      }
    }
  EXPECT_EQ(roof, 8);
}

TEST(BuildingModel, OctreeFromColumnsFillsDownToGround)
{
  const auto g = ajl_test::grid(2, 2);
  const auto c = world::columnsFromHeights(g, {0.0f, 3.0f, 0.0f, 0.0f}, 1.0, 0.0);
  const auto tree = world::octreeFromColumns(c, 0.0);
  // Cell (1,0) spans x 2..4, y 0..2: 2x2 columns of 3 voxels.
  for (double z : {0.5, 1.5, 2.5})
  {
    const auto* n = tree->search(3.5, 0.5, z);
    ASSERT_NE(n, nullptr) << z;
    EXPECT_TRUE(tree->isNodeOccupied(n));
  }
  EXPECT_EQ(tree->search(3.5, 0.5, 3.5), nullptr);
  EXPECT_EQ(tree->search(0.5, 0.5, 0.5), nullptr);
  const auto h = world::projectOctomap(*tree, g, 0.0);
  EXPECT_EQ(h, (std::vector<float>{0.0f, 3.0f, 0.0f, 0.0f}));
}

TEST(BuildingModel, BadMeshesAreClearErrors)
{
  TempDir d;
  ajl_test::writeText(d.file("empty.ply"), "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                           "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                                           "end_header\n");
  ajl_test::writeText(d.file("garbage.obj"), "this is not a mesh\n");
  double z = 0;
  for (const std::string name : {"empty.ply", "garbage.obj", "missing.ply"})
  {
    try
    {
      world::columnsFromMesh(d.file(name), ajl_test::grid(4, 4), 1.0, z);
      ADD_FAILURE() << name << " must not load";
    }
    catch (const world::ScenarioError& e)
    {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(BuildingModel, ReadsBinaryOctomapAndRejectsGarbage)
{
  TempDir d;
  octomap::OcTree tree(0.5);
  addBox(tree, {0, 0, 2, 2, 0, 3});
  ASSERT_TRUE(tree.writeBinary(d.file("b.bt")));
  const auto back = world::readOctomapFile(d.file("b.bt"));
  EXPECT_DOUBLE_EQ(back->getResolution(), 0.5);
  EXPECT_EQ(world::projectOctomap(*back, ajl_test::grid(2, 2), 0.0)[0], 3.0f);
  ASSERT_TRUE(tree.write(d.file("b.ot")));
  const auto full = world::readOctomapFile(d.file("b.ot"));
  EXPECT_EQ(full->getNumLeafNodes(), tree.getNumLeafNodes());
  ajl_test::writeText(d.file("bad.bt"), "not an octree");
  EXPECT_THROW(world::readOctomapFile(d.file("bad.bt")), world::ScenarioError);
  EXPECT_THROW(world::readOctomapFile(d.file("bad.ot")), world::ScenarioError);
}

TEST(BuildingModel, OsmFootprintsWithLevelsHeightAndCourtyard)
{
  if (!world::osmSupported())
    GTEST_SKIP() << "built without libosmium";
  TempDir d;
  // Around lat 0, lon 0: 1e-4 deg ~ 11.1 m. Way 1: a 4-level block (12 m); relation 10: a ring with a courtyard.
  const std::string osm = ajl_test::osmTwoBuildings();
  ajl_test::writeText(d.file("b.osm"), osm);
  world::OsmParams p;
  p.geo_origin = {{0.0, 0.0}};
  const auto g = ajl_test::grid(30, 30);  // 60 m x 60 m
  const auto c = world::columnsFromOsm(d.file("b.osm"), g, 1.0, p);
  auto top = [&](double x, double y) {
    return c.top[static_cast<std::size_t>(std::floor(y) - c.key_y0) * c.nx + static_cast<std::size_t>(std::floor(x) - c.key_x0)];
  };
  EXPECT_NEAR(top(6.5, 6.5), 12.0f, 1e-4);   // 4 levels x 3 m
  EXPECT_NEAR(top(25.5, 25.5), 20.0f, 1e-4);  // in the ring
  EXPECT_TRUE(std::isnan(top(38.5, 38.5)));    // courtyard (inner ring, ~33..44 m)
  EXPECT_TRUE(std::isnan(top(15.5, 15.5)));    // street
  ajl_test::writeText(d.file("bad.osm"), "<osm><node id=");
  EXPECT_THROW(world::columnsFromOsm(d.file("bad.osm"), g, 1.0, p), world::ScenarioError);
}
