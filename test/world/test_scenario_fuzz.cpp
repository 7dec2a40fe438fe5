// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of scenario.yaml (world::loadScenario, then WorldModel::fromScenario on what it accepts): docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"
#include "fuzz_support.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;
using ajl_test::TempDir;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";

/** What a loaded world must satisfy whatever the input was. */
std::string checkWorld(const world::WorldModel& w)
{
  const world::GridGeometry& g = w.geometry();
  if (g.nx <= 0 || g.ny <= 0 || !(g.resolution > 0.0) || !std::isfinite(g.width()) || !std::isfinite(g.height()))
    return "invalid geometry";
  if (w.obstacleMask().size() != g.cellCount() || w.heights().size() != g.cellCount())
    return "rasters do not match the grid";
  if (w.feasibleSet().empty())
    return "empty feasible set accepted";
  for (std::size_t k = 0; k < w.feasibleSet().size(); ++k)
  {
    const auto f = w.featuresOf(w.feasibleSet().cell(k));
    if (!f.allFinite())
      return "non-finite GP feature";
  }
  return "";
}

/** Load dir's scenario.yaml and, when it parses, its world. */
ajl_fuzz::Verdict loadWorld(const std::string& dir)
{
  return ajl_fuzz::classify<world::ScenarioError>(
      [&] {
        const world::Scenario s = world::loadScenario(dir);
        world::WorldParams p;
        p.build_octree = false;
        return checkWorld(world::WorldModel::fromScenario(s, p));
      },
      dir, true, true);
}
}  // namespace

TEST(ScenarioFuzz, MutatedScenarioYamlGivesAWorldOrAClearError)
{
  // Seeds: the bundled tiny_canyon (heights.csv + buildings.ply) and a small heights-only scenario.
  TempDir tiny("ajl_fuzz_tiny"), small("ajl_fuzz_small");
  for (const char* f : {"heights.csv", "buildings.ply"})
    std::filesystem::copy_file(kTiny + "/" + f, tiny.file(f));
  const auto g = ajl_test::grid(8, 6, 2.0, -4.0, 10.0);
  ajl_test::writeHeightsScenario(small.path(), g, ajl_test::boxHeights(g, {{0, 12, 4, 16, 0, 9}}),
                                 "measurement:\n  receiver_height: 1.5\n  noise_variance: 2.5\n  floor_dbm: -110\n");
  const std::string seeds[2] = {ajl_fuzz::readBytes(kTiny + "/scenario.yaml"),
                                ajl_fuzz::readBytes(small.file("scenario.yaml"))};
  const std::string dirs[2] = {tiny.path(), small.path()};

  const ajl_fuzz::Totals t =
      ajl_fuzz::runFuzz("scenario_yaml", ajl_fuzz::fuzzCases(3000), [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
        const std::size_t s = k % 2;
        ajl_fuzz::Mutator m(rng);
        in = k < 2 ? seeds[s] : m.mutate(seeds[s]);  // cases 0 and 1: the seeds themselves
        ajl_fuzz::writeBytes(dirs[s] + "/scenario.yaml", in);
        const ajl_fuzz::Verdict v = loadWorld(dirs[s]);
        return ajl_fuzz::seedMustLoad(k, 2, v);
      });
  ajl_fuzz::expectCleanRun(t, 2);
}

// Regression tests: the minimal inputs of the faults the fuzzing found (docs/RELIABILITY.md).

TEST(ScenarioFuzz, RegressionTopLevelNotAMappingNamesTheLine)
{
  TempDir d;
  ajl_test::writeText(d.file("scenario.yaml"), "- format\n- ajl-scenario/1\n");
  const std::string e = ajl_test_support::errorOf<world::ScenarioError>([&] { world::loadScenario(d.path()); });
  EXPECT_NE(e.find("scenario.yaml:1: expected a YAML mapping"), std::string::npos) << e;
  ajl_test::writeText(d.file("scenario.yaml"), "");
  EXPECT_NE(ajl_test_support::errorOf<world::ScenarioError>([&] { world::loadScenario(d.path()); })
                .find("scenario.yaml:1:"),
            std::string::npos);
}

TEST(ScenarioFuzz, RegressionGridResolutionAndOriginOutOfRangeAreRefused)
{
  // A voxel or cell index of these grids does not fit an int: undefined casts and garbage sizes before the fix.
  TempDir d;
  ajl_test::writeBoxMesh(d.file("b.ply"), {{0, 0, 4, 4, 0, 9}}, false);
  const std::string head = "format: ajl-scenario/1\nbuildings: b.ply\ngrid:\n";
  for (const auto& [grid, key] : std::vector<std::pair<std::string, std::string>>{
           {"  resolution: 1e-300\n  origin: [0, 0]\n  size: [8, 6]\n", "grid.resolution"},
           {"  resolution: 1e308\n  origin: [0, 0]\n  size: [8, 6]\n", "grid.resolution"},
           {"  resolution: 2\n  origin: [1e300, 0]\n  size: [8, 6]\n", "grid.origin"},
           {"  resolution: 100000\n  origin: [0, 0]\n  size: [99999, 1]\n", "grid.size"}})
  {
    ajl_test::writeText(d.file("scenario.yaml"), head + grid);
    const std::string e = ajl_test_support::errorOf<world::ScenarioError>([&] { world::WorldModel::load(d.path()); });
    EXPECT_NE(e.find("key '" + key + "'"), std::string::npos) << grid << " -> " << e;
  }
}

TEST(ScenarioFuzz, RegressionVoxelsTooSmallForTheGridAreAClearError)
{
  TempDir d;
  const auto g = ajl_test::grid(8, 6, 2.0, 9e7, 0.0);
  ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(g.cellCount(), 0.0));
  world::WorldParams p;
  p.octree_resolution_m = 0.01;  // 9e9 voxels from 0: beyond int
  const std::string e = ajl_test_support::errorOf<world::ScenarioError>([&] { world::WorldModel::load(d.path(), p); });
  EXPECT_NE(e.find("key 'grid'"), std::string::npos) << e;
}

TEST(ScenarioFuzz, RegressionMrptGridMismatchIsAScenarioError)
{
  // Far from 0 with millimetre cells, MRPT's float extents lose the cell count: a ScenarioError, not MRPT's
  // std::logic_error (before the fix). The 10 m height-feature disc of 0.001 m cells was also 3e8 offsets
  // (2.5 GB, 5 s) before it was clamped to the grid.
  TempDir d;
  const auto g = ajl_test::grid(10, 10, 0.001, 9e7, 0.0);
  ajl_test::writeHeightsScenario(d.path(), g, std::vector<double>(g.cellCount(), 0.0));
  world::WorldParams p;
  p.build_octree = false;
  const ajl_fuzz::Verdict v = ajl_fuzz::classify<world::ScenarioError>(
      [&] { return checkWorld(world::WorldModel::load(d.path(), p)); }, d.path(), true, true);
  EXPECT_EQ(v.fault, "");
}
