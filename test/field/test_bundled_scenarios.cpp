// SPDX-License-Identifier: BSD-3-Clause
// Checks on the ray-traced scenarios shipped in maps/ (read through the world module, as every user does).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/field/propagation_model.h"
#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
const char* const kBundled[] = {"tiny_canyon", "munich_core", "etoile_square", "munich_large"};

std::string mapDir(const std::string& name)
{
  return std::string(AJL_SOURCE_DIR) + "/maps/" + name;
}

world::WorldModel loadWorld(const std::string& name, bool octree)
{
  world::WorldParams p;
  p.build_octree = octree;
  return world::WorldModel::load(mapDir(name), p);
}
}  // namespace

TEST(BundledScenarios, FieldMaximumOverFIsWithin10mOfTheJammer)
{
  for (const char* name : kBundled)
  {
    SCOPED_TRACE(name);
    const world::WorldModel w = loadWorld(name, false);
    const field::GroundTruth truth = field::GroundTruth::load(w);
    const field::FieldMap& f = *truth.field();
    ASSERT_EQ(truth.jammers().size(), 1u);
    const auto& jp = truth.jammers().front().position;
    const world::Cell c = f.argmax(w.feasibleSet());
    const double d = std::hypot(w.geometry().centerX(c.i) - jp[0], w.geometry().centerY(c.j) - jp[1]);
    EXPECT_LE(d, 10.0);
  }
}

TEST(BundledScenarios, FieldsRespectTheFormat)
{
  for (const char* name : kBundled)
  {
    SCOPED_TRACE(name);
    const world::WorldModel w = loadWorld(name, false);
    const field::GroundTruth truth = field::GroundTruth::load(w);
    const field::FieldMap& f = *truth.field();
    ASSERT_TRUE(w.scenario().measurement.floor_dbm.has_value());
    const double floor = *w.scenario().measurement.floor_dbm;
    const double tx = truth.firstJammer().tx_power_dbm;
    std::size_t at_floor = 0, above = 0;
    for (std::size_t k = 0; k < f.values().size(); ++k)
    {
      if (w.obstacleMask()[k])
        continue;
      const double v = f.values()[k];
      EXPECT_GE(v, floor);
      EXPECT_LT(v, tx - 36.0);  // nothing beats free space at 1 m (36.4 dB at L1)
      (v <= floor ? at_floor : above)++;
    }
    // A ray-traced field has both lit cells and shadow at the floor.
    EXPECT_GT(above, 0u);
    EXPECT_GT(at_floor, 0u);
  }
}

TEST(BundledScenarios, MultiJammerScenariosGiveTheirJammersToTheTruthOnly)
{
  // `jammers:` lists (and `jammers: []`) are ground truth: GroundTruth reads them, the map loader neither reads nor
  // warns about them.
  const std::pair<const char*, std::size_t> multi[] = {
      {"munich_two_far", 2}, {"etoile_two_close", 2}, {"munich_three_weak", 3}, {"tiny_no_jammer", 0}};
  for (const auto& m : multi)
  {
    SCOPED_TRACE(m.first);
    if (!std::filesystem::exists(mapDir(m.first) + "/scenario.yaml"))
      GTEST_SKIP() << "maps/" << m.first << " is not bundled";
    const world::Scenario s = world::loadScenario(mapDir(m.first));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    const field::GroundTruth truth = field::GroundTruth::read(mapDir(m.first));
    EXPECT_TRUE(truth.declaresJammers());
    EXPECT_EQ(truth.jammers().size(), m.second);
    EXPECT_TRUE(truth.warnings().empty());
    EXPECT_FALSE(truth.fieldPath().empty());
  }
}

TEST(BundledScenarios, BuiltInModelPeaksAtTheJammer)
{
  // The built-in model through the world's OctoMap: on the small scenario its maximum is at the jammer too.
  const world::WorldModel w = loadWorld("tiny_canyon", true);
  ASSERT_TRUE(w.octree() != nullptr);
  const field::Jammer jammer = field::GroundTruth::read(w.scenario().file).firstJammer();
  const field::PropagationParams p = field::PropagationParams::fromScenario(w.scenario(), jammer);
  const field::FieldMap f = field::PropagationModel::makeField(w, p);
  const world::Cell c = f.argmax(w.feasibleSet());
  const auto& jp = jammer.position;
  EXPECT_LE(std::hypot(w.geometry().centerX(c.i) - jp[0], w.geometry().centerY(c.j) - jp[1]), 10.0);
  // Behind a building block (seen from the jammer in the canyon) the model is below line of sight at that range.
  const field::PropagationModel open(p, nullptr);
  const world::Cell shadow = w.geometry().cellAt(-45.0, -39.0);  // south edge, behind the block at y -36..-8
  ASSERT_TRUE(f.isFree(shadow));
  const double z = w.groundZ() + p.receiver_height_m;
  EXPECT_LT(f.rss(shadow), open.rss({w.geometry().centerX(shadow.i), w.geometry().centerY(shadow.j), z}) - 10.0);
}
