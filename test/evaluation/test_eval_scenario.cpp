// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/eval_scenario.h"
#include "active_jammer_localization/world/scenario.h"
#include "test_support.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;
using ajl_test_support::TempDir;
using ajl_test_support::writeText;

namespace
{
const char* const kYaml = "format: ajl-scenario/1\nname: %s\ngrid:\n  resolution: 2.0\n  origin: [0.0, 0.0]\n"
                          "  size: [3, 2]\nheights: heights.csv\n";

/** A 3 x 2 open scenario; `extra` is appended to scenario.yaml. */
std::string writeOpen(const TempDir& d, const std::string& name, const std::string& extra, const std::string& field)
{
  writeText(d.file("heights.csv"), "x,y,height_m\n1,1,0\n3,1,0\n5,1,0\n1,3,0\n3,3,0\n5,3,0\n");
  writeText(d.file("field.csv"), field);
  char head[256];
  std::snprintf(head, sizeof(head), kYaml, name.c_str());
  writeText(d.file("scenario.yaml"), std::string(head) + extra);
  return d.path();
}

const char* const kField = "x,y,rss_dbm\n1,1,-60\n3,1,-50\n5,1,nan\n1,3,-70\n3,3,-65\n5,3,-90\n";

std::string loadError(const std::string& dir)
{
  return ajl_test_support::errorOf<world::ScenarioError>([&] { EvalScenario::load(dir, std::nullopt); });
}
}  // namespace

TEST(EvalScenario, LoadsMapTruthAndSimulator)
{
  TempDir d;
  writeOpen(d, "a,b", "field: field.csv\njammer: {position: [3, 1, 2]}\nmeasurement: {noise_variance: 4, floor_dbm: -100}\n",
            kField);
  const auto s = EvalScenario::load(d.path(), std::nullopt);
  EXPECT_EQ(s->name, "a_b");  // a CSV field: no commas
  EXPECT_EQ(s->world.feasibleSet().size(), 6u);
  ASSERT_EQ(s->truth.jammers().size(), 1u);
  EXPECT_DOUBLE_EQ(s->simulator->params().noise_variance, 4.0);  // the scenario's
  EXPECT_DOUBLE_EQ(s->simulator->expected({1, 0}), -50.0);
  EXPECT_DOUBLE_EQ(s->simulator->expected({2, 0}), -100.0);  // NaN in a free cell reads as the floor...
  EXPECT_EQ(s->truth.field()->filledCells(), 1u);            // ... and is counted
  EXPECT_EQ(s->world.octree(), nullptr);                      // the evaluation needs no OctoMap
  EXPECT_DOUBLE_EQ(EvalScenario::load(d.path(), 1.5)->simulator->params().noise_variance, 1.5);  // override
}

TEST(EvalScenario, NeedsAFieldAndJammerKeys)
{
  TempDir d;
  writeOpen(d, "t", "jammer: {position: [3, 1, 2]}\n", kField);
  std::string msg = loadError(d.path());
  EXPECT_NE(msg.find(d.file("scenario.yaml")), std::string::npos) << msg;
  EXPECT_NE(msg.find("'field'"), std::string::npos) << msg;
  writeOpen(d, "t", "field: field.csv\n", kField);
  msg = loadError(d.path());
  EXPECT_NE(msg.find("'jammer'"), std::string::npos) << msg;
  // jammers: [] is a valid no-jammer scenario: it loads, and every error metric is NaN.
  writeOpen(d, "t", "field: field.csv\njammers: []\n", kField);
  const auto s = EvalScenario::load(d.path(), std::nullopt);
  EXPECT_TRUE(s->truth.jammers().empty());
}
