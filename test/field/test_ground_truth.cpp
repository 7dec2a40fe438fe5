// SPDX-License-Identifier: BSD-3-Clause
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/world_model.h"
#include "field/field_fixtures.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;
using ajl_field_test::smallFieldCsv;
using ajl_field_test::TempDir;
using ajl_field_test::writeText;

namespace
{
// smallGrid(): 5 x 4 cells at 2 m, origin (-4, 10).
const char* const kHead = "format: ajl-scenario/1\ngrid:\n  resolution: 2.0\n  origin: [-4.0, 10.0]\n  size: [5, 4]\n"
                          "heights: heights.csv\n";

/** A scenario directory with heights (obstacles of smallObstacles()), field.csv and the given extra YAML. */
void writeScenario(const TempDir& d, const std::string& extra)
{
  std::string h = "x,y,height_m\n";
  const world::GridGeometry g = ajl_field_test::smallGrid();
  const std::vector<std::uint8_t> o = ajl_field_test::smallObstacles();
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      h += std::to_string(g.centerX(i)) + "," + std::to_string(g.centerY(j)) + "," +
           (o[j * g.nx + i] ? "10" : "0") + "\n";
  writeText(d.file("heights.csv"), h);
  writeText(d.file("field.csv"), smallFieldCsv());
  writeText(d.file("scenario.yaml"), std::string(kHead) + extra);
}

std::string readError(const std::string& dir)
{
  return ajl_test_support::errorOf<world::ScenarioError>([&] { field::GroundTruth::read(dir); });
}
}  // namespace

TEST(GroundTruth, ReadsOneJammerAndTheFieldPath)
{
  TempDir d;
  writeScenario(d, "field: field.csv\njammer:\n  position: [1, 2, 3]\n  tx_power_dbm: 20\n  frequency_hz: 1.2e9\n");
  const field::GroundTruth t = field::GroundTruth::read(d.path());
  EXPECT_EQ(t.file(), d.file("scenario.yaml"));
  EXPECT_TRUE(t.declaresJammers());
  ASSERT_EQ(t.jammers().size(), 1u);
  EXPECT_DOUBLE_EQ(t.jammers()[0].position[2], 3.0);
  EXPECT_DOUBLE_EQ(t.jammers()[0].tx_power_dbm, 20.0);
  EXPECT_DOUBLE_EQ(t.jammers()[0].frequency_hz, 1.2e9);
  EXPECT_EQ(t.fieldPath(), d.file("field.csv"));
  EXPECT_FALSE(t.hasField());  // read() reads no raster
  EXPECT_THROW(t.field(), world::ScenarioError);
  EXPECT_TRUE(t.warnings().empty());
}

TEST(GroundTruth, ReadsAJammersListWithDefaults)
{
  TempDir d;
  writeScenario(d, "jammers:\n  - {position: [1, 2, 3], tx_power_dbm: 27}\n  - position: [4, 5, 6]\n"
                   "    colour: red\n");
  const field::GroundTruth t = field::GroundTruth::read(d.path());
  ASSERT_EQ(t.jammers().size(), 2u);
  EXPECT_DOUBLE_EQ(t.jammers()[0].tx_power_dbm, 27.0);
  EXPECT_DOUBLE_EQ(t.jammers()[1].position[0], 4.0);
  EXPECT_DOUBLE_EQ(t.jammers()[1].tx_power_dbm, 30.0);       // default
  EXPECT_DOUBLE_EQ(t.jammers()[1].frequency_hz, 1575.42e6);  // default: GPS L1
  EXPECT_DOUBLE_EQ(t.firstJammer().position[1], 2.0);
  ASSERT_EQ(t.warnings().size(), 1u);
  EXPECT_NE(t.warnings()[0].find("jammers[1].colour"), std::string::npos) << t.warnings()[0];
  EXPECT_TRUE(t.fieldPath().empty());
}

TEST(GroundTruth, EmptyListAndNoKeyMeanNoJammer)
{
  TempDir d;
  writeScenario(d, "jammers: []\n");
  const field::GroundTruth empty = field::GroundTruth::read(d.path());
  EXPECT_TRUE(empty.declaresJammers());
  EXPECT_TRUE(empty.jammers().empty());
  writeScenario(d, "");
  const field::GroundTruth none = field::GroundTruth::read(d.path());
  EXPECT_FALSE(none.declaresJammers());
  const std::string msg = ajl_test_support::errorOf<world::ScenarioError>([&] { none.firstJammer(); });
  EXPECT_NE(msg.find(d.file("scenario.yaml") + ": key 'jammer'"), std::string::npos) << msg;
}

TEST(GroundTruth, MalformedJammersNameFileKeyAndLine)
{
  TempDir d;
  struct Case
  {
    std::string yaml, expect;
  };
  const std::vector<Case> cases = {
      {"jammer:\n  tx_power_dbm: 3\n", "jammer.position"},
      {"jammer: {position: [1, 2]}\n", "jammer.position"},
      {"jammer: [1, 2, 3]\n", "'jammer'"},
      {"jammer: {position: [1, 2, 3], frequency_hz: -5}\n", "jammer.frequency_hz"},
      {"jammers: {position: [1, 2, 3]}\n", "'jammers'"},
      {"jammers:\n  - {position: [1, 2, 3]}\n  - {position: [1, two, 3]}\n", "jammers[1].position[1]"},
      {"jammers:\n  - {position: [1, 2, 3]}\n  - 7\n", "jammers[1]"},
      {"jammer: {position: [1, 2, 3]}\njammers: []\n", "not both"},
      {"field: nowhere.csv\n", "nowhere.csv"},
  };
  for (const Case& c : cases)
  {
    writeScenario(d, c.yaml);
    const std::string msg = readError(d.path());
    EXPECT_NE(msg.find(d.file("scenario.yaml")), std::string::npos) << "must name the file: " << msg << "\n" << c.yaml;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
  }
  writeScenario(d, "jammers:\n  - {position: [1, 2, 3]}\n  - {position: [1, two, 3]}\n");
  EXPECT_NE(readError(d.path()).find("scenario.yaml:9:"), std::string::npos) << readError(d.path());
}

TEST(GroundTruth, LoadReadsTheFieldOntoTheWorld)
{
  TempDir d;
  writeScenario(d, "field: field.csv\njammer: {position: [0, 12, 2]}\nmeasurement: {floor_dbm: -80}\n");
  world::WorldParams wp;
  wp.build_octree = false;
  const world::WorldModel w = world::WorldModel::load(d.path(), wp);
  const field::GroundTruth t = field::GroundTruth::load(w);
  ASSERT_TRUE(t.hasField());
  EXPECT_DOUBLE_EQ(t.field()->rss({1, 2}), -71.0);
  EXPECT_EQ(t.field()->geometry().nx, 5);
  EXPECT_THROW(t.field()->rss({2, 1}), std::invalid_argument);  // an obstacle of the world
  // A NaN in a free cell: refused by default, the floor for the evaluation.
  std::string csv = smallFieldCsv();
  csv.replace(csv.find("-50.000000"), 10, "nan");
  writeText(d.file("field.csv"), csv);
  EXPECT_THROW(field::GroundTruth::load(w), world::ScenarioError);
  const field::GroundTruth lenient = field::GroundTruth::load(w, field::NanInFree::kFloor);
  EXPECT_DOUBLE_EQ(lenient.field()->rss({0, 0}), -80.0);
  EXPECT_EQ(lenient.field()->filledCells(), 1u);
}
