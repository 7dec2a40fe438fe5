// SPDX-License-Identifier: BSD-3-Clause
// Smoke test of scripts/make_scenario.py (Sionna RT): generates a small scenario into a temp directory and
// reads it back through the world and field modules. Skipped, with the reason printed, when Sionna is not
// installed (CI does not need it). Python: $AJL_SIONNA_PYTHON, else <repo>/.venv-sionna/bin/python.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/world/world_model.h"
#include "field/field_fixtures.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
std::string sionnaPython()
{
  const char* env = std::getenv("AJL_SIONNA_PYTHON");
  return env ? env : std::string(AJL_SOURCE_DIR) + "/.venv-sionna/bin/python";
}
}  // namespace

// Empty when Sionna can run, else the reason to skip.
std::string skipReason(const std::string& py)
{
  if (!std::filesystem::exists(py))
    return "Sionna RT not installed (no " + py + "); run scripts/make_scenario.py --setup-venv";
  if (std::system((py + " -c 'import sionna.rt' > /dev/null 2>&1").c_str()) != 0)
    return py + " cannot import sionna.rt; run scripts/make_scenario.py --setup-venv";
  return "";
}

TEST(GeneratorSmoke, MakesALoadableScenario)
{
  const std::string py = sionnaPython();
  const std::string skip = skipReason(py);
  if (!skip.empty())
    GTEST_SKIP() << skip;
  ajl_field_test::TempDir dir;
  const std::string out = dir.file("smoke");
  const std::string cmd = py + " " + AJL_SOURCE_DIR + "/scripts/make_scenario.py --scene simple_street_canyon " +
                          "--out " + out + " --area -60 -20 -20 20 --jammer -45 1 --samples 3e5 --seed 3 > " +
                          dir.file("log.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ajl_test_support::readText(dir.file("log.txt"));
  for (const char* f : {"scenario.yaml", "heights.csv", "field.csv", "buildings.ply", "preview.png", "README.md"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const std::string log = ajl_test_support::readText(dir.file("log.txt"));
  EXPECT_NE(log.find("free-space check"), std::string::npos) << log;
  EXPECT_NE(log.find("free-space check PASS"), std::string::npos) << log;

  const world::WorldModel w = world::WorldModel::load(out);
  const field::GroundTruth truth = field::GroundTruth::load(w);
  const field::FieldMap& f = *truth.field();
  EXPECT_EQ(w.geometry().nx, 20);
  EXPECT_EQ(w.geometry().ny, 20);
  EXPECT_GT(w.obstacleShare(), 0.1);  // the canyon's building blocks are in the area
  const world::Cell c = f.argmax(w.feasibleSet());
  const auto& jp = truth.firstJammer().position;
  EXPECT_LE(std::hypot(w.geometry().centerX(c.i) - jp[0], w.geometry().centerY(c.j) - jp[1]), 10.0);
  EXPECT_NEAR(jp[2] - w.groundZ(), 3.0, 0.1);  // jammer 3 m above the ground, off the receiver plane
}

TEST(GeneratorSmoke, FollowsSlopedGround)
{
  // test/data/field/sloped_ground_scene.xml: ground z = 0.1 x, one building with its roof at z = 22 m.
  const std::string py = sionnaPython();
  const std::string skip = skipReason(py);
  if (!skip.empty())
    GTEST_SKIP() << skip;
  ajl_field_test::TempDir dir;
  const std::string out = dir.file("slope");
  const std::string cmd = py + " " + AJL_SOURCE_DIR + "/scripts/make_scenario.py --scene " + TEST_DATA_DIR +
                          "/field/sloped_ground_scene.xml --out " + out +
                          " --area -40 -30 40 30 --jammer -20 0 --samples 3e5 --seed 3 > " + dir.file("log.txt") +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ajl_test_support::readText(dir.file("log.txt"));
  const std::string log = ajl_test_support::readText(dir.file("log.txt"));
  EXPECT_NE(log.find("mesh following the ground"), std::string::npos) << log;
  EXPECT_NE(log.find("free-space check PASS"), std::string::npos) << log;
  world::WorldParams wp;
  wp.build_octree = false;
  const world::WorldModel w = world::WorldModel::load(out, wp);
  const field::GroundTruth truth = field::GroundTruth::load(w);
  const field::FieldMap& f = *truth.field();
  const auto& jp = truth.firstJammer().position;
  EXPECT_NEAR(jp[2], 0.1 * -20.0 + 3.0, 0.1);  // z includes the ground elevation at the jammer
  // Heights are above the local ground: the roof (z = 22) over the cell at x = 15 (ground 1.5 m).
  const world::Cell roof = w.geometry().cellAt(15.0, 1.0);
  EXPECT_NEAR(w.heights()[w.geometry().linear(roof)], 22.0 - 0.1 * w.geometry().centerX(roof.i), 0.3);
  EXPECT_LT(w.heights()[w.geometry().linear(w.geometry().cellAt(-35.0, 20.0))], 0.5);  // open slope: no obstacle
  const world::Cell c = f.argmax(w.feasibleSet());
  EXPECT_LE(std::hypot(w.geometry().centerX(c.i) - jp[0], w.geometry().centerY(c.j) - jp[1]), 10.0);
}
