// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of field.csv (field::FieldMap::load, both NaN policies): docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"
#include "field_fixtures.h"
#include "fuzz_support.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";

struct FieldSeed
{
  std::string text;
  world::GridGeometry grid;
  std::vector<std::uint8_t> obstacle;
  std::optional<double> floor_dbm;
};
}  // namespace

TEST(FieldMapFuzz, MutatedFieldCsvGivesAFieldOrAClearError)
{
  world::WorldParams p;
  p.build_octree = false;
  const world::WorldModel tiny = world::WorldModel::load(kTiny, p);
  const std::vector<FieldSeed> seeds = {
      {ajl_fuzz::readBytes(kTiny + "/field.csv"), tiny.geometry(), tiny.obstacleMask(),
       tiny.scenario().measurement.floor_dbm},
      {ajl_field_test::smallFieldCsv(), ajl_field_test::smallGrid(), ajl_field_test::smallObstacles(), std::nullopt}};
  ajl_field_test::TempDir d("ajl_fuzz_field");
  const std::string path = d.file("field.csv");

  const ajl_fuzz::Totals t =
      ajl_fuzz::runFuzz("field_csv", ajl_fuzz::fuzzCases(3000), [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
        const FieldSeed& s = seeds[k % seeds.size()];
        ajl_fuzz::Mutator m(rng);
        in = k < seeds.size() ? s.text : m.mutate(s.text);
        ajl_fuzz::writeBytes(path, in);
        const field::NanInFree policy = rng.chance(50) ? field::NanInFree::kFloor : field::NanInFree::kReject;
        // The whole-file error ("no finite value in the field") names no line: only the file is required here; the
        // reader's line-level messages are those of heights.csv (RasterCsvFuzz).
        const ajl_fuzz::Verdict v = ajl_fuzz::classify<world::ScenarioError>(
            [&]() -> std::string {
              const field::FieldMap f = field::FieldMap::load(path, s.grid, s.obstacle, policy, s.floor_dbm);
              for (std::size_t c = 0; c < s.obstacle.size(); ++c)
              {
                const world::Cell cell = s.grid.cellOfLinear(c);
                if (s.obstacle[c] == 0 && !std::isfinite(f.rss(cell)))
                  return "non-finite value in a free cell";
              }
              return "";
            },
            path, false, true);
        return ajl_fuzz::seedMustLoad(k, seeds.size(), v);
      });
  ajl_fuzz::expectCleanRun(t, seeds.size());
}
