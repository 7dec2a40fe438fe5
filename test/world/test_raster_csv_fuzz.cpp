// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of heights.csv (world::readRasterCsv, then WorldModel::fromScenario): docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "active_jammer_localization/world/raster_csv.h"
#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"
#include "fuzz_support.h"
#include "scenario_fixtures.h"

namespace world = active_jammer_localization::world;
using ajl_test::TempDir;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";
}  // namespace

TEST(RasterCsvFuzz, MutatedHeightsCsvGivesARasterOrAClearError)
{
  TempDir tiny("ajl_fuzz_tiny"), small("ajl_fuzz_small");
  for (const char* f : {"scenario.yaml", "buildings.ply", "heights.csv"})
    std::filesystem::copy_file(kTiny + "/" + f, tiny.file(f));
  const auto g = ajl_test::grid(8, 6, 2.0, -4.0, 10.0);
  ajl_test::writeHeightsScenario(small.path(), g, ajl_test::boxHeights(g, {{0, 12, 4, 16, 0, 9}}));
  const std::string seeds[2] = {ajl_fuzz::readBytes(kTiny + "/heights.csv"),
                                ajl_fuzz::readBytes(small.file("heights.csv"))};
  const world::Scenario scenarios[2] = {world::loadScenario(tiny.path()), world::loadScenario(small.path())};

  const ajl_fuzz::Totals t =
      ajl_fuzz::runFuzz("heights_csv", ajl_fuzz::fuzzCases(3000), [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
        const std::size_t s = k % 2;
        ajl_fuzz::Mutator m(rng);
        in = k < 2 ? seeds[s] : m.mutate(seeds[s]);
        const world::Scenario& sc = scenarios[s];
        ajl_fuzz::writeBytes(sc.heights_path, in);
        const bool allow_nan = rng.chance(20);
        ajl_fuzz::Verdict v = ajl_fuzz::classify<world::ScenarioError>(
            [&]() -> std::string {
              const std::vector<double> h = world::readRasterCsv(sc.heights_path, sc.grid, "height_m", allow_nan);
              if (h.size() != sc.grid.cellCount())
                return "wrong number of values";
              for (double x : h)
                if (std::isinf(x) || (std::isnan(x) && !allow_nan))
                  return "non-finite value accepted";
              return "";
            },
            sc.heights_path, true, true);
        if (v.valid && !allow_nan)  // the raster as a map: may still be refused (no free cell), naming the scenario
          v = ajl_fuzz::classify<world::ScenarioError>(
              [&]() -> std::string {
                world::WorldParams p;
                p.build_octree = false;
                return world::WorldModel::fromScenario(sc, p).feasibleSet().empty() ? "empty feasible set" : "";
              },
              sc.directory, false, true);
        return ajl_fuzz::seedMustLoad(k, 2, v);
      });
  ajl_fuzz::expectCleanRun(t, 2);
}

TEST(RasterCsvFuzz, RegressionHugeGridWithAShortFileFailsWithoutReservingTheGrid)
{
  // 10^8 cells pass loadScenario; before the fix the reader reserved 800 MB for them before reading one row.
  TempDir d;
  ajl_test::writeText(d.file("heights.csv"), "x,y,height_m\n1,1,0\n");
  const auto g = ajl_test::grid(10000, 10000, 2.0, 0.0, 0.0);
  const std::string e = ajl_test_support::errorOf<world::ScenarioError>(
      [&] { world::readRasterCsv(d.file("heights.csv"), g, "height_m", false); });
  EXPECT_NE(e.find("heights.csv:2: has 1 rows, grid.size needs 100000000"), std::string::npos) << e;
}
