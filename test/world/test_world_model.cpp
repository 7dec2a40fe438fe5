// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <octomap/OcTree.h>

#include <cmath>

#include "active_jammer_localization/world/building_model.h"
#include "active_jammer_localization/world/world_model.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;
using ajl_test::Box;
using ajl_test::TempDir;

namespace
{
/** 20 x 16 cells: a 15 m block (cells i 2..4, j 2..5), an 8 m ring around a closed courtyard, a 0.4 m wall. */
std::vector<double> ringHeights(const world::GridGeometry& g)
{
  std::vector<double> h(g.cellCount(), 0.0);
  for (int j = 2; j <= 5; ++j)
    for (int i = 2; i <= 4; ++i)
      h[g.linear({i, j})] = 15.0;
  // Ring around the courtyard cell (13, 9): cells i 12..14, j 8..10 except the centre.
  for (int j = 8; j <= 10; ++j)
    for (int i = 12; i <= 14; ++i)
      if (!(i == 13 && j == 9))
        h[g.linear({i, j})] = 8.0;
  h[g.linear({17, 2})] = 0.4;  // below obstacle_min_height_m: free
  return h;
}
}  // namespace

TEST(WorldModel, HeightsScenarioObstaclesFeasibleSetAndCourtyard)
{
  TempDir d;
  const auto g = ajl_test::grid(20, 16);
  ajl_test::writeHeightsScenario(d.path(), g, ringHeights(g));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_EQ(w.geometry().nx, 20);
  EXPECT_TRUE(w.isObstacle({2, 2}));
  EXPECT_TRUE(w.isObstacle({4, 5}));
  EXPECT_FALSE(w.isObstacle({5, 5}));
  EXPECT_FALSE(w.isObstacle({17, 2}));
  EXPECT_TRUE(w.isObstacle({12, 8}));
  // The enclosed courtyard is free but not in F.
  EXPECT_FALSE(w.isObstacle({13, 9}));
  EXPECT_FALSE(w.feasibleSet().contains({13, 9}));
  EXPECT_EQ(w.feasibleSet().size(), 20u * 16u - 12u - 8u - 1u);
  EXPECT_EQ(w.buildingCount(), 2);
  EXPECT_NEAR(w.obstacleShare(), 20.0 / 320.0, 1e-12);
  EXPECT_FLOAT_EQ(w.heights()[g.linear({3, 3})], 15.0f);
  ASSERT_TRUE(w.octree());
  EXPECT_DOUBLE_EQ(w.octree()->getResolution(), 1.0);
  EXPECT_FALSE(w.stageTimings().empty());
}

TEST(WorldModel, MeshAndHeightsImportGiveTheSameObstacleGrid)
{
  TempDir d;
  const auto g = ajl_test::grid(24, 20, 2.0, -20.0, 10.0);
  const std::vector<Box> boxes = {{-16, 14, -6, 22, 0, 12}, {0, 12, 4, 40, 0, 30}, {10, 30, 18, 34, 0, 5},
                                  {-20, 40, -14, 50, 0, 7}};
  ajl_test::writeHeightsScenario(d.path(), g, ajl_test::boxHeights(g, boxes));
  const world::WorldModel from_heights = world::WorldModel::load(d.path());
  for (bool obj : {false, true})
  {
    const std::string mesh = obj ? "buildings.obj" : "buildings.ply";
    ajl_test::writeBoxMesh(d.file(mesh), boxes, obj);
    ajl_test::writeText(d.file("mesh.yaml"), ajl_test::scenarioYaml(g, "buildings: " + mesh + "\n"));
    const world::WorldModel from_mesh = world::WorldModel::load(d.file("mesh.yaml"));
    EXPECT_EQ(from_mesh.obstacleMask(), from_heights.obstacleMask()) << mesh;
    EXPECT_EQ(from_mesh.heights(), from_heights.heights()) << mesh;
    EXPECT_EQ(from_mesh.feasibleSet().size(), from_heights.feasibleSet().size());
    EXPECT_EQ(from_mesh.buildingCount(), 4);
  }
}

TEST(WorldModel, HeightsWinOverADisagreeingMeshWithAWarning)
{
  TempDir d;
  const auto g = ajl_test::grid(10, 10);
  const std::vector<Box> boxes = {{4, 4, 8, 8, 0, 10}};
  world::writeRasterCsv(d.file("heights.csv"), g, "height_m", ajl_test::boxHeights(g, boxes));
  ajl_test::writeBoxMesh(d.file("b.ply"), {{4, 4, 10, 8, 0, 10}}, false);  // one cell column wider
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(g, "heights: heights.csv\nbuildings: b.ply\n"));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_TRUE(w.isObstacle({3, 3}));
  EXPECT_FALSE(w.isObstacle({4, 3}));
  ASSERT_EQ(w.warnings().size(), 1u);
  EXPECT_NE(w.warnings()[0].find("disagree on 2 of 100"), std::string::npos) << w.warnings()[0];
  ASSERT_TRUE(w.octree());
  EXPECT_NE(w.octree()->search(9.5, 5.5, 5.5), nullptr);  // the OctoMap still comes from the mesh
}

TEST(WorldModel, FromOctomapProjectsBoxesAndExcludesCourtyard)
{
  const auto g = ajl_test::grid(8, 8);
  octomap::OcTree tree(1.0);
  // Ring of cells i 2..4, j 2..4 (x, y 4..10) around courtyard cell (3,3); 6 m high.
  for (double x = 4.5; x < 10; x += 1)
    for (double y = 4.5; y < 10; y += 1)
      if (!(x > 6 && x < 8 && y > 6 && y < 8))
        for (double z = 0.5; z < 6; z += 1)
          tree.updateNode(x, y, z, true);
  world::WorldModel w;
  ASSERT_TRUE(world::WorldModel::fromOctomap(tree, g, world::WorldParams(), w));
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
    {
      const bool ring = i >= 2 && i <= 4 && j >= 2 && j <= 4 && !(i == 3 && j == 3);
      EXPECT_EQ(w.isObstacle({i, j}), ring) << i << "," << j;
    }
  EXPECT_FALSE(w.feasibleSet().contains({3, 3}));
  EXPECT_EQ(w.feasibleSet().size(), 64u - 9u);
  world::WorldModel untouched;
  EXPECT_FALSE(world::WorldModel::fromOctomap(tree, ajl_test::grid(0, 8), world::WorldParams(), untouched));
  EXPECT_EQ(untouched.geometry().nx, 0);
}

TEST(WorldModel, MrptGridStoresFreeProbability)
{
  TempDir d;
  const auto g = ajl_test::grid(20, 16, 2.0, 1.0, -3.0);  // origin not a multiple of the resolution
  ajl_test::writeHeightsScenario(d.path(), g, ringHeights(g));
  const world::WorldModel w = world::WorldModel::load(d.path());
  const auto& m = w.occupancyGrid();
  ASSERT_EQ(static_cast<int>(m.getSizeX()), 20);
  ASSERT_EQ(static_cast<int>(m.getSizeY()), 16);
  EXPECT_FLOAT_EQ(m.getResolution(), 2.0f);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      EXPECT_EQ(m.getCell(i, j) < 0.5f, w.isObstacle({i, j})) << i << "," << j;
}

TEST(WorldModel, MrptGridKeepsCellCountsForAnyOrigin)
{
  for (double ox : {-3.0, -1.0, -0.5, 0.3, 1.0, 7.0, 1001.0})
  {
    TempDir d;
    const auto g = ajl_test::grid(7, 5, 2.0, ox, -ox);
    ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(35, 0.0));
    const world::WorldModel w = world::WorldModel::load(d.path());
    EXPECT_EQ(static_cast<int>(w.occupancyGrid().getSizeX()), 7) << ox;
    EXPECT_EQ(static_cast<int>(w.occupancyGrid().getSizeY()), 5) << ox;
  }
}

TEST(WorldModel, FeaturesAreNormalisedGridCoordinatesAndHeight)
{
  TempDir d;
  const auto g = ajl_test::grid(20, 16, 2.0, 100.0, 50.0);
  ajl_test::writeHeightsScenario(d.path(), g, ringHeights(g));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_DOUBLE_EQ(w.featureLengthScale(), 40.0);
  const auto f = w.featuresOf({0, 15});
  EXPECT_DOUBLE_EQ(f[0], 1.0 / 40.0);
  EXPECT_DOUBLE_EQ(f[1], 31.0 / 40.0);
  const Eigen::MatrixXd x = w.gpFeatures();
  ASSERT_EQ(x.rows(), static_cast<Eigen::Index>(w.feasibleSet().size()));
  EXPECT_TRUE(x.row(7).isApprox(w.featuresOf(w.feasibleSet().cell(7))));
  EXPECT_GE(x.col(2).minCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(x.col(2).maxCoeff(), 1.0);
  // Next to the 15 m block (NeighbourhoodMax, 10 m): the top; far from every building: 0.
  EXPECT_DOUBLE_EQ(w.heightFeatureAt({5, 3}), 1.0);
  EXPECT_DOUBLE_EQ(w.heightFeatureAt({19, 15}), 0.0);
  EXPECT_THROW(w.featuresOf({20, 0}), std::out_of_range);

  world::WorldParams literal;
  literal.height_feature = world::HeightFeature::Literal;
  const world::WorldModel wl = world::WorldModel::load(d.path(), literal);
  // The paper's raw height is 0 on every free cell; only the sub-threshold wall (17,2) is non-zero on F.
  EXPECT_DOUBLE_EQ(wl.heightFeatureAt({17, 2}), 1.0);
  EXPECT_DOUBLE_EQ(wl.heightFeatureAt({5, 3}), 0.0);
  EXPECT_EQ((wl.gpFeatures().col(2).array() > 0.0).count(), 1);
}

TEST(WorldModel, BrokenScenariosThrowScenarioError)
{
  TempDir d;
  const auto g = ajl_test::grid(4, 4);
  // Wrong raster size: grid says 4 x 4, file has 3 x 4.
  world::writeRasterCsv(d.file("heights.csv"), ajl_test::grid(3, 4), "height_m", std::vector<double>(12, 0.0));
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(g, "heights: heights.csv\n"));
  EXPECT_THROW(world::WorldModel::load(d.path()), world::ScenarioError);
  // Everything is a building: no feasible set.
  ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(16, 20.0));
  EXPECT_THROW(world::WorldModel::load(d.path()), world::ScenarioError);
  // .osm without geo_origin.
  ajl_test::writeText(d.file("b.osm"), "<osm version=\"0.6\"></osm>\n");
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(g, "buildings: b.osm\n"));
  EXPECT_THROW(world::WorldModel::load(d.path()), world::ScenarioError);
  // Empty mesh.
  ajl_test::writeText(d.file("b.obj"), "# nothing\n");
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(g, "buildings: b.obj\n"));
  EXPECT_THROW(world::WorldModel::load(d.path()), world::ScenarioError);
}

TEST(WorldModel, MeshOutsideTheGridLoadsWithAWarning)
{
  TempDir d;
  ajl_test::writeBoxMesh(d.file("b.ply"), {{100, 100, 110, 110, 0, 10}}, false);
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(ajl_test::grid(5, 5), "buildings: b.ply\n"));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_EQ(w.feasibleSet().size(), 25u);
  ASSERT_EQ(w.warnings().size(), 1u);
  EXPECT_NE(w.warnings()[0].find("no roof"), std::string::npos);
}

TEST(WorldModel, OsmScenarioExtrudesFootprintsAndExcludesCourtyard)
{
  if (!world::osmSupported())
    GTEST_SKIP() << "built without libosmium";
  TempDir d;
  ajl_test::writeText(d.file("b.osm"), ajl_test::osmTwoBuildings());
  ajl_test::writeText(d.file("scenario.yaml"),
                      ajl_test::scenarioYaml(ajl_test::grid(30, 30), "buildings: b.osm\ngeo_origin: [0.0, 0.0]\n"));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_TRUE(w.isObstacle({3, 3}));     // (7, 7) m: the 4-level block
  EXPECT_FLOAT_EQ(w.heights()[w.geometry().linear({3, 3})], 12.0f);
  EXPECT_TRUE(w.isObstacle({13, 13}));   // (27, 27) m: the ring
  EXPECT_FALSE(w.isObstacle({19, 19}));  // (39, 39) m: the courtyard ...
  EXPECT_FALSE(w.feasibleSet().contains({19, 19}));  // ... is not reachable
  EXPECT_TRUE(w.feasibleSet().contains({8, 8}));
}

TEST(WorldModel, BinaryOctomapScenarioLoads)
{
  TempDir d;
  octomap::OcTree tree(1.0);
  for (double x = 2.5; x < 6; x += 1)
    for (double y = 0.5; y < 2; y += 1)
      for (double z = 0.5; z < 4; z += 1)
        tree.updateNode(x, y, z, true);
  ASSERT_TRUE(tree.writeBinary(d.file("b.bt")));
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(ajl_test::grid(4, 4), "buildings: b.bt\n"));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_TRUE(w.isObstacle({1, 0}));
  EXPECT_TRUE(w.isObstacle({2, 0}));
  EXPECT_FALSE(w.isObstacle({0, 0}));
  EXPECT_FALSE(w.isObstacle({1, 1}));
  EXPECT_FLOAT_EQ(w.heights()[1], 4.0f);
}
