// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "active_jammer_localization/world/scenario.h"
#include "active_jammer_localization/world/scenario_yaml.h"
#include "scenario_fixtures.h"

using active_jammer_localization::world::ScenarioError;
using active_jammer_localization::world::ScenarioYaml;
using ajl_test::TempDir;
using ajl_test::writeText;

namespace
{
template <typename F>
std::string errorOf(F&& f)
{
  return ajl_test_support::errorOf<ScenarioError>(std::forward<F>(f));
}
}  // namespace

TEST(ScenarioYaml, OpensTheDirectoryOrTheFileAndChecksTheFormat)
{
  TempDir d;
  writeText(d.file("scenario.yaml"), "format: ajl-scenario/1\nsize: [3, 4]\n");
  writeText(d.file("other.yaml"), "format: ajl-scenario/1\n");
  EXPECT_EQ(ScenarioYaml(d.path()).file(), d.file("scenario.yaml"));
  EXPECT_EQ(ScenarioYaml(d.file("other.yaml")).directory(), d.path());
  writeText(d.file("bad.yaml"), "format: ajl-scenario/9\n");
  EXPECT_NE(errorOf([&] { ScenarioYaml y(d.file("bad.yaml")); }).find("bad.yaml:1: key 'format'"), std::string::npos);
  writeText(d.file("list.yaml"), "- 1\n- 2\n");
  EXPECT_NE(errorOf([&] { ScenarioYaml y(d.file("list.yaml")); }).find("mapping"), std::string::npos);
  EXPECT_THROW(ScenarioYaml(d.file("none.yaml")), ScenarioError);
}

TEST(ScenarioYaml, ReadersNameKeyIndexAndLine)
{
  TempDir d;
  writeText(d.file("data.csv"), "x\n");
  writeText(d.file("scenario.yaml"), "format: ajl-scenario/1\nsize: [3, four]\nn: 2.5\nrel: data.csv\n"
                                     "gone: nothing.csv\nextra: 1\n");
  const ScenarioYaml y(d.path());
  EXPECT_DOUBLE_EQ(y.readDouble(y.root()["n"], "n"), 2.5);
  EXPECT_NE(errorOf([&] { y.readList(y.root()["size"], "size", 2); }).find("scenario.yaml:2: key 'size[1]'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { y.readList(y.root()["n"], "n", 2); }).find("list of 2 numbers"), std::string::npos);
  EXPECT_EQ(y.resolvePath(y.root()["rel"], "rel"), d.file("data.csv"));
  EXPECT_NE(errorOf([&] { y.resolvePath(y.root()["gone"], "gone"); }).find("nothing.csv"), std::string::npos);
  std::vector<std::string> warnings;
  y.warnUnknown(y.root(), "", {"format", "size", "n", "rel", "gone"}, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("scenario.yaml:6: unknown key 'extra'"), std::string::npos) << warnings[0];
}
