// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing of the ground-truth keys of scenario.yaml (field::GroundTruth::read: jammer, jammers, field):
// docs/RELIABILITY.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/scenario.h"
#include "field_fixtures.h"
#include "fuzz_support.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

TEST(GroundTruthFuzz, MutatedJammerKeysGiveJammersOrAClearError)
{
  const std::string maps = std::string(AJL_SOURCE_DIR) + "/maps";
  ajl_field_test::TempDir d("ajl_fuzz_truth");
  std::filesystem::copy_file(maps + "/tiny_canyon/field.csv", d.file("field.csv"));
  // One jammer (tiny_canyon) and a list of three (munich_three_weak).
  const std::vector<std::string> seeds = {ajl_fuzz::readBytes(maps + "/tiny_canyon/scenario.yaml"),
                                          ajl_fuzz::readBytes(maps + "/munich_three_weak/scenario.yaml")};
  const std::string yaml = d.file("scenario.yaml");

  const ajl_fuzz::Totals t =
      ajl_fuzz::runFuzz("ground_truth", ajl_fuzz::fuzzCases(3000), [&](std::size_t k, ajl_fuzz::Rng& rng, std::string& in) {
        ajl_fuzz::Mutator m(rng);
        in = k < seeds.size() ? seeds[k] : m.mutate(seeds[k % seeds.size()]);
        ajl_fuzz::writeBytes(yaml, in);
        const ajl_fuzz::Verdict v = ajl_fuzz::classify<world::ScenarioError>(
            [&]() -> std::string {
              const field::GroundTruth g = field::GroundTruth::read(d.path());
              for (const field::Jammer& j : g.jammers())
                if (!std::isfinite(j.position[0] + j.position[1] + j.position[2] + j.tx_power_dbm) ||
                    !(j.frequency_hz > 0.0) || !std::isfinite(j.frequency_hz))
                  return "non-finite jammer accepted";
              return "";
            },
            yaml, true, true);
        return ajl_fuzz::seedMustLoad(k, seeds.size(), v);
      });
  ajl_fuzz::expectCleanRun(t, seeds.size());
}
