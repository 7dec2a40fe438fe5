// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/scenario.h"
#include "field/field_fixtures.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;
using ajl_field_test::smallFieldCsv;
using ajl_field_test::smallGrid;
using ajl_field_test::smallObstacles;
using ajl_field_test::TempDir;
using ajl_field_test::writeText;

namespace
{
// Loading must fail with a ScenarioError whose message contains every given fragment.
void expectLoadError(const std::string& text, const std::vector<std::string>& fragments)
{
  TempDir dir;
  const std::string path = dir.file("field.csv");
  writeText(path, text);
  try
  {
    field::FieldMap::load(path, smallGrid(), smallObstacles());
    ADD_FAILURE() << "no error for:\n" << text;
  }
  catch (const world::ScenarioError& e)
  {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const std::string& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' missing in: " << msg;
  }
}

// Lines of smallFieldCsv() (index 0 = header) and back.
std::vector<std::string> lines()
{
  std::vector<std::string> out;
  const std::string text = smallFieldCsv();
  std::size_t pos = 0;
  while (pos < text.size())
  {
    const std::size_t end = text.find('\n', pos);
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& l)
{
  std::string s;
  for (const std::string& x : l)
    s += x + "\n";
  return s;
}

// smallFieldCsv() with line `line` (1 = header) replaced.
std::string withLine(int line, const std::string& replacement)
{
  const std::string text = smallFieldCsv();
  std::string out;
  std::size_t pos = 0;
  for (int n = 1; pos < text.size(); ++n)
  {
    const std::size_t end = text.find('\n', pos);
    out += (n == line ? replacement : text.substr(pos, end - pos)) + "\n";
    pos = end + 1;
  }
  return out;
}
}  // namespace

TEST(FieldMap, LoadsValuesOntoTheGrid)
{
  TempDir dir;
  writeText(dir.file("field.csv"), smallFieldCsv());
  const field::FieldMap f = field::FieldMap::load(dir.file("field.csv"), smallGrid(), smallObstacles());
  EXPECT_DOUBLE_EQ(f.rss({0, 0}), -50.0);
  EXPECT_DOUBLE_EQ(f.rss({4, 3}), -50.0 - 4 - 30);
  EXPECT_DOUBLE_EQ(f.rss({1, 2}), -71.0);
  EXPECT_TRUE(std::isnan(f.values()[1 * 5 + 2]));
  // Map-frame lookup: cell (1, 2) spans x in [-2, 0), y in [14, 16).
  EXPECT_DOUBLE_EQ(f.rssAt(-1.9, 15.99), -71.0);
}

TEST(FieldMap, SaveLoadRoundTrip)
{
  const world::GridGeometry g = smallGrid();
  std::vector<double> v(g.cellCount());
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = -110.0 + 1.2345 * static_cast<double>(k);
  const field::FieldMap a(g, smallObstacles(), v);
  TempDir dir;
  a.save(dir.file("out.csv"));
  const field::FieldMap b = field::FieldMap::load(dir.file("out.csv"), g, smallObstacles());
  ASSERT_EQ(a.values().size(), b.values().size());
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    if (smallObstacles()[k])
      EXPECT_TRUE(std::isnan(b.values()[k]));
    else
      EXPECT_NEAR(a.values()[k], b.values()[k], 1e-3) << k;
  }
}

TEST(FieldMap, MalformedFilesNameFileAndLine)
{
  expectLoadError("x,y,height_m\n", {":1:", "header"});
  expectLoadError(withLine(3, "-1,11"), {":3:"});                         // too few columns
  expectLoadError(withLine(4, "0,11,abc"), {":4:"});                      // not a number
  expectLoadError(withLine(2, "-2.9,11,-50"), {":2:", "centre"});        // x off the cell centre
  expectLoadError(withLine(2, "-3,11.5,-50"), {":2:", "centre"});        // y off the cell centre
  expectLoadError(withLine(2, "-3,11,nan"), {":2:", "free cell (0, 0)"});  // NaN in a free cell
  expectLoadError(withLine(3, "-1,11,inf"), {":3:"});                     // infinite value
  // Rows out of order: first two data rows swapped.
  {
    std::vector<std::string> l = lines();
    std::swap(l[1], l[2]);
    expectLoadError(join(l), {":2:"});
  }
  // Too few rows: drop the last line.
  {
    std::string t = smallFieldCsv();
    t = t.substr(0, t.rfind('\n', t.size() - 2) + 1);
    expectLoadError(t, {"rows"});
  }
  // Too many rows.
  expectLoadError(smallFieldCsv() + "7,17,-50\n", {":22:"});
  // Missing file.
  EXPECT_THROW(field::FieldMap::load("/nonexistent/field.csv", smallGrid(), smallObstacles()), world::ScenarioError);
  // Mask of the wrong size.
  EXPECT_THROW(field::FieldMap::load("/nonexistent/field.csv", smallGrid(), std::vector<std::uint8_t>(3, 0)),
               std::invalid_argument);
}

TEST(FieldMap, NanLineNumberSkipsBlankLines)
{
  std::vector<std::string> l = lines();
  l[3] = "1,11,nan";             // free cell (2, 0)
  l.insert(l.begin() + 2, "");  // a blank line before it: it is now on line 5
  TempDir dir;
  writeText(dir.file("f.csv"), join(l));
  try
  {
    field::FieldMap::load(dir.file("f.csv"), smallGrid(), smallObstacles());
    ADD_FAILURE() << "no error";
  }
  catch (const world::ScenarioError& e)
  {
    EXPECT_NE(std::string(e.what()).find(":5:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("free cell (2, 0)"), std::string::npos) << e.what();
  }
}

TEST(FieldMap, NanInFreeCellsCanReadAsTheFloor)
{
  std::vector<std::string> l = lines();
  l[1] = "-3,11,nan";  // free cell (0, 0)
  l[3] = "1,11,nan";   // free cell (2, 0)
  TempDir dir;
  writeText(dir.file("f.csv"), join(l));
  EXPECT_THROW(field::FieldMap::load(dir.file("f.csv"), smallGrid(), smallObstacles()), world::ScenarioError);
  const field::FieldMap floored = field::FieldMap::load(dir.file("f.csv"), smallGrid(), smallObstacles(),
                                                        field::NanInFree::kFloor, -95.0);
  EXPECT_DOUBLE_EQ(floored.rss({0, 0}), -95.0);
  EXPECT_DOUBLE_EQ(floored.rss({2, 0}), -95.0);
  EXPECT_DOUBLE_EQ(floored.rss({1, 0}), -51.0);  // finite values stay
  EXPECT_EQ(floored.filledCells(), 2u);
  // Without a floor: the weakest finite value of the file, -50 - 4 - 30.
  const field::FieldMap lowest = field::FieldMap::load(dir.file("f.csv"), smallGrid(), smallObstacles(),
                                                       field::NanInFree::kFloor);
  EXPECT_DOUBLE_EQ(lowest.rss({0, 0}), -84.0);
  EXPECT_EQ(lowest.filledCells(), 2u);
  // Obstacles stay NaN and are not counted.
  EXPECT_TRUE(std::isnan(lowest.values()[1 * 5 + 2]));
}

TEST(FieldMap, OffMapAndObstacleRequestsThrow)
{
  TempDir dir;
  writeText(dir.file("field.csv"), smallFieldCsv());
  const field::FieldMap f = field::FieldMap::load(dir.file("field.csv"), smallGrid(), smallObstacles());
  EXPECT_THROW(f.rss({-1, 0}), std::out_of_range);
  EXPECT_THROW(f.rss({5, 0}), std::out_of_range);
  EXPECT_THROW(f.rss({0, 4}), std::out_of_range);
  EXPECT_THROW(f.rss({2, 1}), std::invalid_argument);
  EXPECT_THROW(f.rssAt(-4.01, 11.0), std::out_of_range);
  EXPECT_THROW(f.rssAt(6.0, 11.0), std::out_of_range);  // x = origin + width is outside
  EXPECT_THROW(f.rssAt(std::numeric_limits<double>::quiet_NaN(), 11.0), std::out_of_range);
  EXPECT_THROW(f.rssAt(1.0, 13.0), std::invalid_argument);  // cell (2, 1)
  EXPECT_FALSE(f.isFree({2, 1}));
  EXPECT_TRUE(f.isFree({0, 0}));
  EXPECT_FALSE(f.isFree({9, 9}));
}

TEST(FieldMap, ConstructorRejectsBadRasters)
{
  const world::GridGeometry g = smallGrid();
  std::vector<double> v(g.cellCount(), -60.0);
  EXPECT_THROW(field::FieldMap(g, smallObstacles(), std::vector<double>(3, 0.0)), std::invalid_argument);
  EXPECT_THROW(field::FieldMap(g, std::vector<std::uint8_t>(2, 0), v), std::invalid_argument);
  v[7] = std::numeric_limits<double>::quiet_NaN();  // cell (2, 1) is an obstacle: NaN is fine there
  EXPECT_NO_THROW(field::FieldMap(g, smallObstacles(), v));
  v[8] = std::numeric_limits<double>::infinity();  // free cell (3, 1)
  EXPECT_THROW(field::FieldMap(g, smallObstacles(), v), std::invalid_argument);
  world::GridGeometry empty;
  EXPECT_THROW(field::FieldMap(empty, {}, {}), std::invalid_argument);
}

TEST(FieldMap, ArgmaxOverFeasibleSet)
{
  const world::GridGeometry g = smallGrid();
  std::vector<std::uint8_t> o = smallObstacles();
  // Make cell (4, 3) a free island (not in F) by blocking (3, 3) and (4, 2).
  o[3 * 5 + 3] = 1;
  o[2 * 5 + 4] = 1;
  std::vector<double> v(g.cellCount(), -80.0);
  v[3 * 5 + 4] = -10.0;  // the island: highest, but not in F
  v[0 * 5 + 1] = -20.0;  // highest cell of F
  const field::FieldMap f(g, o, v);
  const world::FeasibleSet fs(g, o);
  ASSERT_FALSE(fs.contains({4, 3}));
  EXPECT_EQ(f.argmax(fs), (world::Cell{1, 0}));
  EXPECT_THROW(f.argmax(world::FeasibleSet()), std::invalid_argument);
}
