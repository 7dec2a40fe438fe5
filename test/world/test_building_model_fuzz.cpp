// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of the building-model loaders (PLY/OBJ meshes through Assimp, .bt/.ot OctoMaps, .osm footprints through
// libosmium), each through WorldModel::fromScenario without heights.csv, so the projection runs too:
// docs/RELIABILITY.md.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>

#include "active_jammer_localization/world/building_model.h"
#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"
#include "fuzz_support.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;
using ajl_test::TempDir;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";

/** Fuzz one building file format: every case writes a mutation of one of `seeds` to dir/fuzz<ext> and loads the
 *  scenario `base` with that file as its only building model. */
ajl_fuzz::Totals fuzzBuildings(const std::string& name, const TempDir& dir, const std::string& ext,
                               const world::Scenario& base, const std::vector<std::string>& seeds, std::size_t cases)
{
  world::Scenario s = base;
  s.heights_path.clear();
  s.buildings_path = dir.file("fuzz" + ext);
  return ajl_fuzz::runFuzz(name, cases, [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
    const std::size_t which = k % seeds.size();
    ajl_fuzz::Mutator m(rng);
    in = k < seeds.size() ? seeds[which] : m.mutate(seeds[which]);
    ajl_fuzz::writeBytes(s.buildings_path, in);
    world::WorldParams p;
    p.build_octree = rng.chance(50);
    const ajl_fuzz::Verdict v = ajl_fuzz::classify<world::ScenarioError>(
        [&]() -> std::string {
          const world::WorldModel w = world::WorldModel::fromScenario(s, p);
          if (w.heights().size() != s.grid.cellCount() || w.feasibleSet().empty())
            return "rasters do not match the grid or F is empty";
          for (float h : w.heights())
            if (!std::isfinite(h) || h < 0.0f)
              return "non-finite or negative projected height";
          return std::isfinite(w.groundZ()) ? "" : "non-finite ground elevation";
        },
        dir.path(), false, true);
    return ajl_fuzz::seedMustLoad(k, seeds.size(), v);
  });
}

}  // namespace

TEST(BuildingModelFuzz, MutatedPlyMeshesGiveAWorldOrAClearError)
{
  TempDir d("ajl_fuzz_ply");
  const world::Scenario tiny = world::loadScenario(kTiny);
  ajl_test::writeBoxMesh(d.file("seed.ply"), {{-60, -30, -40, -10, 0, 12}, {-20, 0, 10, 20, 0, 25}}, false);
  // Binary PLY (the bundled file) and ASCII PLY.
  const std::vector<std::string> ply = {ajl_fuzz::readBytes(kTiny + "/buildings.ply"),
                                        ajl_fuzz::readBytes(d.file("seed.ply"))};
  ajl_fuzz::expectCleanRun(fuzzBuildings("mesh_ply", d, ".ply", tiny, ply, ajl_fuzz::fuzzCases(2000)), ply.size());
}

TEST(BuildingModelFuzz, MutatedObjMeshesGiveAWorldOrAClearError)
{
  TempDir d("ajl_fuzz_obj");
  const world::Scenario tiny = world::loadScenario(kTiny);
  ajl_test::writeBoxMesh(d.file("seed.obj"), {{-60, -30, -40, -10, 0, 12}, {-20, 0, 10, 20, 0, 25}}, true);
  const std::vector<std::string> obj = {ajl_fuzz::readBytes(d.file("seed.obj"))};
  // Assimp and libosmium take ~10 ms a case: fewer cases by default than the other loaders.
  ajl_fuzz::expectCleanRun(fuzzBuildings("mesh_obj", d, ".obj", tiny, obj, ajl_fuzz::fuzzCases(400)), obj.size());
}

TEST(BuildingModelFuzz, MutatedOctomapsGiveAWorldOrAClearError)
{
  TempDir d("ajl_fuzz_octomap");
  const auto g = ajl_test::grid(12, 10, 2.0, 0.0, 0.0);
  const world::Scenario small = [&] {
    ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(g.cellCount(), 0.0));
    return world::loadScenario(d.path());
  }();
  const std::vector<double> h = ajl_test::boxHeights(g, {{2, 2, 8, 6, 0, 9}, {12, 10, 18, 18, 0, 4}});
  const std::vector<float> hf(h.begin(), h.end());
  const auto tree = world::octreeFromColumns(world::columnsFromHeights(g, hf, 1.0, 0.0), 0.0);
  ASSERT_TRUE(tree->writeBinary(d.file("seed.bt")));
  ASSERT_TRUE(tree->write(d.file("seed.ot")));
  const std::vector<std::string> bt = {ajl_fuzz::readBytes(d.file("seed.bt"))};
  ajl_fuzz::expectCleanRun(fuzzBuildings("octomap_bt", d, ".bt", small, bt, ajl_fuzz::fuzzCases(2000)), 1);
  const std::vector<std::string> ot = {ajl_fuzz::readBytes(d.file("seed.ot"))};
  ajl_fuzz::expectCleanRun(fuzzBuildings("octomap_ot", d, ".ot", small, ot, ajl_fuzz::fuzzCases(2000)), 1);
}

TEST(BuildingModelFuzz, MutatedOsmFootprintsGiveAWorldOrAClearError)
{
  if (!world::osmSupported())
    GTEST_SKIP() << "built without libosmium";
  TempDir d("ajl_fuzz_osm");
  const auto g = ajl_test::grid(32, 32, 2.0, 0.0, 0.0);
  ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(g.cellCount(), 0.0));
  world::Scenario s = world::loadScenario(d.path());
  s.geo_origin = std::array<double, 2>{{0.0, 0.0}};
  const std::vector<std::string> osm = {ajl_test::osmTwoBuildings()};
  ajl_fuzz::expectCleanRun(fuzzBuildings("osm", d, ".osm", s, osm, ajl_fuzz::fuzzCases(500)), 1);
}

TEST(BuildingModelFuzz, RegressionFarAndTallMeshVerticesLoad)
{
  // A small roof 1e30 m up and a triangle 1e30 m across: before the fix, undefined int casts of its column range
  // and an extrusion loop of up to 2^31 voxels per column; now the roof is clamped to the octree's key range.
  TempDir d;
  ajl_test::writeText(d.file("b.ply"), "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                                       "end_header\n0 0 1e30\n4 0 1e30\n0 4 1e30\n1e30 1e30 5\n-1e30 1e30 5\n"
                                       "0 -1e30 5\n3 0 1 2\n3 3 4 5\n");
  ajl_test::writeText(d.file("scenario.yaml"), ajl_test::scenarioYaml(ajl_test::grid(8, 6), "buildings: b.ply\n"));
  const world::WorldModel w = world::WorldModel::load(d.path());
  EXPECT_TRUE(w.isObstacle({0, 0}));   // under the tall roof
  EXPECT_FALSE(w.isObstacle({5, 4}));  // under the far triangle, at ground level
  EXPECT_DOUBLE_EQ(w.groundZ(), 5.0);
  ASSERT_TRUE(w.octree());
}

TEST(BuildingModelFuzz, RegressionOctomapResolutionMustBePositiveAndFinite)
{
  TempDir d;
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(1.0f, 1.0f, 1.0f), true);
  ASSERT_TRUE(tree.writeBinary(d.file("ok.bt")));
  std::string bytes = ajl_fuzz::readBytes(d.file("ok.bt"));
  const std::size_t at = bytes.find("res 0.5");
  ASSERT_NE(at, std::string::npos);
  for (const std::string res : {"res 0  ", "res -1 ", "res nan"})
  {
    ajl_fuzz::writeBytes(d.file("bad.bt"), bytes.substr(0, at) + res + bytes.substr(at + 7));
    const std::string e =
        ajl_test_support::errorOf<world::ScenarioError>([&] { world::readOctomapFile(d.file("bad.bt")); });
    EXPECT_NE(e.find("bad.bt"), std::string::npos) << res << ": " << e;
  }
}

TEST(BuildingModelFuzz, RegressionOsmCoordinateThatOverflowsLibosmiumIsRefused)
{
  if (!world::osmSupported())
    GTEST_SKIP() << "built without libosmium";
  // libosmium 2.19 multiplies "1e18" up in int64 before its range check (UBSan: signed integer overflow).
  TempDir d;
  std::string osm = ajl_test::osmTwoBuildings();
  osm.replace(osm.find("lat=\"0.00002\""), 13, "lat=\"1e18\"");
  ajl_test::writeText(d.file("b.osm"), osm);
  world::OsmParams p;
  const std::string e = ajl_test_support::errorOf<world::ScenarioError>(
      [&] { world::columnsFromOsm(d.file("b.osm"), ajl_test::grid(8, 8), 1.0, p); });
  EXPECT_NE(e.find("b.osm:3: attribute lat='1e18' is not a plain decimal coordinate"), std::string::npos) << e;
}

TEST(BuildingModelFuzz, RegressionMalformedPlyIsAClearErrorNotAnAssimpCrash)
{
  // Assimp 5.2.5's PLY importer hung on the first input (a header cut inside "end_header", fuzz seed 1 case 20)
  // and crashed on bodies shorter than their header's counts or with out-of-range indices; our reader refuses them.
  TempDir d;
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\n";
  const std::string face_ok = std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 13);
  const std::string bad_index = std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x09\x00\x00\x00", 13);
  const std::string vertices(36, '\0');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {header + "end_h", "m.ply:9: unknown PLY header line 'end_h'"},
      {header + "end_header\n" + vertices.substr(0, 20), "element 'vertex' 1"},
      {header + "end_header\n" + vertices + face_ok.substr(0, 6), "element 'face' 0"},
      {header + "end_header\n" + vertices + bad_index, "vertex index 9.000000 is not one of the 3"},
      {"ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n", "count larger than the file"}};
  for (const auto& [bytes, expected] : cases)
  {
    ajl_fuzz::writeBytes(d.file("m.ply"), bytes);
    double min_z = 0.0;
    const std::string e = ajl_test_support::errorOf<world::ScenarioError>(
        [&] { world::columnsFromMesh(d.file("m.ply"), ajl_test::grid(4, 4), 1.0, min_z); });
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  }
  ajl_fuzz::writeBytes(d.file("m.ply"), header + "end_header\n" + vertices + face_ok);
  double min_z = 1.0;  // the well-formed file: a degenerate triangle raises no roof but loads
  EXPECT_NO_THROW(world::columnsFromMesh(d.file("m.ply"), ajl_test::grid(4, 4), 1.0, min_z));
  EXPECT_EQ(min_z, 0.0);
}

TEST(BuildingModelFuzz, RegressionTruncatedOctomapIsAClearErrorNotUnboundedAllocation)
{
  // OctoMap 1.9 reads past the end of a truncated node stream and allocated until the fuzz run was killed
  // (octomap_bt / octomap_ot, first 100 cases); the structure is now checked before OctoMap reads it.
  TempDir d;
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(1.0f, 1.0f, 1.0f), true);
  ASSERT_TRUE(tree.writeBinary(d.file("ok.bt")));
  ASSERT_TRUE(tree.write(d.file("ok.ot")));
  for (const std::string ext : {".bt", ".ot"})
  {
    const std::string bytes = ajl_fuzz::readBytes(d.file("ok" + ext));
    const std::size_t data = bytes.find("data\n") + 5;
    ajl_fuzz::writeBytes(d.file("cut" + ext), bytes.substr(0, data + 1));
    const std::string e =
        ajl_test_support::errorOf<world::ScenarioError>([&] { world::readOctomapFile(d.file("cut" + ext)); });
    EXPECT_NE(e.find("node data truncated"), std::string::npos) << ext << ": " << e;
  }
}
