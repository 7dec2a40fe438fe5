// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <string>

#include "active_jammer_localization/world/scenario.h"
#include "scenario_fixtures.h"

using active_jammer_localization::world::loadScenario;
using active_jammer_localization::world::Scenario;
using active_jammer_localization::world::ScenarioError;
using ajl_test::TempDir;
using ajl_test::writeText;

namespace
{
/** Message of the ScenarioError thrown by loadScenario, or "" when it loads. */
std::string loadError(const std::string& path)
{
  try
  {
    loadScenario(path);
  }
  catch (const ScenarioError& e)
  {
    return e.what();
  }
  return "";
}

const char* const kGrid = "grid:\n  resolution: 2.0\n  origin: [10.0, -4.0]\n  size: [3, 2]\n";
}  // namespace

TEST(Scenario, LoadsEveryDocumentedKey)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  writeText(d.file("field.csv"), "x,y,rss_dbm\n");
  writeText(d.file("scenario.yaml"), std::string("format: ajl-scenario/1\nname: town\nframe_id: world\n") + kGrid +
                                         "heights: heights.csv\nfield: ./field.csv\n"
                                         "jammer:\n  position: [1, 2, 3]\n  tx_power_dbm: 20\n  frequency_hz: 1.2e9\n"
                                         "measurement:\n  receiver_height: 2.0\n  noise_variance: 4\n"
                                         "  floor_dbm: -100\ngeo_origin: [48.1, 11.5]\nsource: \"test\"\n");
  const Scenario s = loadScenario(d.path());  // directory form
  EXPECT_EQ(s.name, "town");
  EXPECT_EQ(s.frame_id, "world");
  EXPECT_DOUBLE_EQ(s.grid.resolution, 2.0);
  EXPECT_DOUBLE_EQ(s.grid.origin_x, 10.0);
  EXPECT_DOUBLE_EQ(s.grid.origin_y, -4.0);
  EXPECT_EQ(s.grid.nx, 3);
  EXPECT_EQ(s.grid.ny, 2);
  EXPECT_EQ(s.file, d.file("scenario.yaml"));
  EXPECT_EQ(s.heights_path, d.file("heights.csv"));
  EXPECT_TRUE(s.buildings_path.empty());
  EXPECT_DOUBLE_EQ(s.measurement.receiver_height, 2.0);
  EXPECT_DOUBLE_EQ(s.measurement.noise_variance, 4.0);
  ASSERT_TRUE(s.measurement.floor_dbm.has_value());
  EXPECT_DOUBLE_EQ(*s.measurement.floor_dbm, -100.0);
  ASSERT_TRUE(s.geo_origin.has_value());
  EXPECT_DOUBLE_EQ((*s.geo_origin)[0], 48.1);
  EXPECT_EQ(s.source, "test");
  // The ground-truth keys (jammer, field) are known keys, but not the map's: no warning, nothing stored.
  EXPECT_TRUE(s.warnings.empty());
}

TEST(Scenario, GroundTruthKeysAreNeitherReadNorWarned)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  // A jammers list and a field that does not even exist: the map loader skips both (field::GroundTruth reads them).
  writeText(d.file("scenario.yaml"), std::string("format: ajl-scenario/1\n") + kGrid +
                                         "heights: heights.csv\nfield: missing.csv\n"
                                         "jammers:\n  - {position: [1, 2, 3]}\n  - {position: oops}\n");
  const Scenario s = loadScenario(d.path());
  EXPECT_TRUE(s.warnings.empty());
}

TEST(Scenario, OptionalKeysTakeDocumentedDefaults)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  writeText(d.file("s.yaml"), std::string("format: ajl-scenario/1\n") + kGrid + "heights: heights.csv\n");
  const Scenario s = loadScenario(d.file("s.yaml"));  // explicit YAML path
  EXPECT_EQ(s.frame_id, "map");
  EXPECT_FALSE(s.measurement.floor_dbm.has_value());
  EXPECT_DOUBLE_EQ(s.measurement.noise_variance, 2.5);
  EXPECT_DOUBLE_EQ(s.measurement.receiver_height, 1.5);
}

TEST(Scenario, UnknownKeysAreWarningsNotErrors)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  writeText(d.file("scenario.yaml"), std::string("format: ajl-scenario/1\n") + kGrid +
                                         "heights: heights.csv\ncolour: red\nmeasurement:\n  antenna: patch\n");
  const Scenario s = loadScenario(d.path());
  ASSERT_EQ(s.warnings.size(), 2u);
  const std::string all = s.warnings[0] + s.warnings[1];
  EXPECT_NE(all.find("colour"), std::string::npos);
  EXPECT_NE(all.find("measurement.antenna"), std::string::npos);
}

TEST(Scenario, MalformedInputGivesErrorNamingFileAndKey)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  const std::string yaml = d.file("scenario.yaml");
  struct Case
  {
    std::string text;
    std::string expect;  // must appear in the message
  };
  const std::vector<Case> cases = {
      {std::string("format: ajl-scenario/2\n") + kGrid + "heights: heights.csv\n", "format"},
      {std::string(kGrid) + "heights: heights.csv\n", "'format'"},
      {"format: ajl-scenario/1\nheights: heights.csv\n", "'grid'"},
      {"format: ajl-scenario/1\ngrid:\n  resolution: 2\n  origin: [0, 0]\nheights: heights.csv\n", "grid.size"},
      {"format: ajl-scenario/1\ngrid:\n  resolution: -2\n  origin: [0, 0]\n  size: [3, 2]\nheights: heights.csv\n",
       "grid.resolution"},
      {"format: ajl-scenario/1\ngrid:\n  resolution: 2\n  origin: [0, 0]\n  size: [3.5, 2]\nheights: heights.csv\n",
       "grid.size"},
      {"format: ajl-scenario/1\ngrid:\n  resolution: two\n  origin: [0, 0]\n  size: [3, 2]\nheights: heights.csv\n",
       "grid.resolution"},
      {"format: ajl-scenario/1\ngrid:\n  resolution: 2\n  origin: [0, 0]\n  size: [90000, 90000]\nheights: heights.csv\n",
       "too large"},
      {std::string("format: ajl-scenario/1\n") + kGrid, "'heights'"},
      {std::string("format: ajl-scenario/1\n") + kGrid + "heights: missing.csv\n", "missing.csv"},
      {"format: ajl-scenario/1\ngrid: [1, 2\n", "malformed YAML"},
  };
  for (const Case& c : cases)
  {
    writeText(yaml, c.text);
    const std::string msg = loadError(yaml);
    EXPECT_NE(msg.find(yaml), std::string::npos) << "message must name the file: " << msg << "\n" << c.text;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
  }
}

TEST(Scenario, ErrorNamesTheLine)
{
  TempDir d;
  writeText(d.file("heights.csv"), "x,y,height_m\n");
  writeText(d.file("scenario.yaml"), "format: ajl-scenario/1\ngrid:\n  resolution: 2\n  origin: [0, 0]\n"
                                     "  size: [3, zero]\nheights: heights.csv\n");
  EXPECT_NE(loadError(d.path()).find("scenario.yaml:5:"), std::string::npos) << loadError(d.path());
}

TEST(Scenario, MissingDirectoryIsAnError)
{
  EXPECT_THROW(loadScenario("/nonexistent/ajl/scenario"), ScenarioError);
}
