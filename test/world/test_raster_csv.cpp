// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "active_jammer_localization/world/raster_csv.h"
#include "active_jammer_localization/world/scenario.h"
#include "scenario_fixtures.h"

using active_jammer_localization::world::readRasterCsv;
using active_jammer_localization::world::ScenarioError;
using active_jammer_localization::world::writeRasterCsv;
using ajl_test::TempDir;
using ajl_test::writeText;

namespace
{
std::string readError(const std::string& path, const std::string& text, bool allow_nan = false)
{
  writeText(path, text);
  try
  {
    readRasterCsv(path, ajl_test::grid(2, 2, 1.0), "height_m", allow_nan);
  }
  catch (const ScenarioError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RasterCsv, ReadsRowsInRasterOrder)
{
  TempDir d;
  writeText(d.file("h.csv"), "x,y,height_m\n0.5,0.5,1\n1.5,0.5,2\n0.5,1.5,3\n1.5,1.5,4\n");
  const auto v = readRasterCsv(d.file("h.csv"), ajl_test::grid(2, 2, 1.0), "height_m", false);
  EXPECT_EQ(v, (std::vector<double>{1, 2, 3, 4}));
}

TEST(RasterCsv, ToleratesCrlfSpacesAndTrailingBlankLine)
{
  TempDir d;
  writeText(d.file("h.csv"), "x, y, height_m\r\n0.5,0.5,1\r\n1.5 , 0.5,2\r\n0.5,1.5,3\r\n1.5,1.5,4\r\n\r\n");
  EXPECT_EQ(readRasterCsv(d.file("h.csv"), ajl_test::grid(2, 2, 1.0), "height_m", false).size(), 4u);
}

TEST(RasterCsv, RoundTripsThroughWriter)
{
  TempDir d;
  const auto g = ajl_test::grid(3, 2, 2.0, -10.0, 4.0);
  const std::vector<double> values = {0, 1.5, NAN, 3, 4, 5.25};
  writeRasterCsv(d.file("f.csv"), g, "rss_dbm", values);
  const auto back = readRasterCsv(d.file("f.csv"), g, "rss_dbm", true);
  ASSERT_EQ(back.size(), values.size());
  EXPECT_TRUE(std::isnan(back[2]));
  EXPECT_DOUBLE_EQ(back[5], 5.25);
}

TEST(RasterCsv, BrokenFilesNameFileAndLine)
{
  TempDir d;
  const std::string p = d.file("h.csv");
  struct Case
  {
    std::string text, expect;
    bool allow_nan;
  };
  const std::vector<Case> cases = {
      {"x,y,rss_dbm\n0.5,0.5,1\n", ":1: bad header", false},
      {"", ":1: empty file", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,2\n0.5,1.5,3\n", ":4: has 3 rows", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,2\n0.5,1.5,3\n1.5,1.5,4\n2.5,1.5,4\n", ":6: more rows", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5\n", ":3: expected 3", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,2,7\n", ":3: expected 3 columns", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,abc\n", ":3: column 3", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,nan\n", ":3: NaN", false},
      {"x,y,height_m\n0.5,0.5,1\n1.5,0.5,inf\n", ":3: infinite", true},
      {"x,y,height_m\n0.5,0.5,1\n0.5,1.5,2\n", ":3: x,y", false},  // column-major order
      {"x,y,height_m\n0.5,0.5,1\n1.502,0.5,2\n", ":3: x,y", false},
  };
  for (const Case& c : cases)
  {
    const std::string msg = readError(p, c.text, c.allow_nan);
    EXPECT_NE(msg.find(p + c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
  }
}

TEST(RasterCsv, CentreWithinToleranceIsAccepted)
{
  TempDir d;
  EXPECT_EQ(readError(d.file("h.csv"), "x,y,height_m\n0.5004,0.5,1\n1.5,0.4996,2\n0.5,1.5,3\n1.5,1.5,4\n"), "");
}

TEST(RasterCsv, MissingFileIsAnError)
{
  EXPECT_THROW(readRasterCsv("/nonexistent/h.csv", ajl_test::grid(2, 2), "height_m", false), ScenarioError);
}
