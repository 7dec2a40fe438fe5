// SPDX-License-Identifier: BSD-3-Clause
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/plots.h"
#include "test_support.h"

using namespace active_jammer_localization::evaluation;
using ajl_test_support::TempDir;
using ajl_test_support::writeText;
namespace fs = std::filesystem;

namespace
{
const std::string kShare = "share/active_jammer_localization/scripts/plot_results.py";
}

TEST(Plots, CandidatesInSearchOrder)
{
  PlotSearch s;
  s.cmake_prefix_path = "/ws/devel:/opt/ros/noetic";
  s.ros_package_path = "/ws/src:/nowhere";
  s.executable = "/inst/lib/active_jammer_localization/ajl_eval";
  EXPECT_EQ(plotScriptCandidates(s),
            (std::vector<std::string>{"/ws/devel/" + kShare, "/opt/ros/noetic/" + kShare,
                                      "/ws/src/active_jammer_localization/scripts/plot_results.py",
                                      "/nowhere/active_jammer_localization/scripts/plot_results.py", "/inst/" + kShare}));
  s.env_script = "/env/plot.py";
  EXPECT_EQ(plotScriptCandidates(s), std::vector<std::string>{"/env/plot.py"});
  s.explicit_script = "/flag/plot.py";
  EXPECT_EQ(plotScriptCandidates(s), std::vector<std::string>{"/flag/plot.py"});
}

TEST(Plots, FindsTheFirstExistingScriptAndThePackageOnTheRosPath)
{
  TempDir d;
  fs::create_directories(d.file("pkg/scripts"));
  writeText(d.file("pkg/package.xml"), "<package><name>active_jammer_localization</name></package>");
  writeText(d.file("pkg/scripts/plot_results.py"), "");
  PlotSearch s;
  s.cmake_prefix_path = d.file("empty_prefix");
  s.ros_package_path = d.file("pkg");  // the package itself is on the path
  EXPECT_EQ(findPlotScript(s), d.file("pkg/scripts/plot_results.py"));
  s.ros_package_path = d.file("none");
  EXPECT_EQ(findPlotScript(s), "");
}

TEST(Plots, TheDevelSpaceHoldsTheScriptWhereTheExecutablesPrefixPointsTo)
{
  // This test binary lives in <devel>/lib/active_jammer_localization/ like ajl_eval; the build links the script
  // to <devel>/share/active_jammer_localization/scripts/.
  const PlotSearch env = PlotSearch::fromEnvironment("");
  ASSERT_FALSE(env.executable.empty());
  PlotSearch only_exe;
  only_exe.executable = env.executable;
  const std::string found = findPlotScript(only_exe);
  ASSERT_FALSE(found.empty()) << "no plot script next to " << env.executable;
  EXPECT_TRUE(fs::equivalent(found, std::string(AJL_SOURCE_DIR) + "/scripts/plot_results.py")) << found;
}

TEST(Plots, ProgramsRunWithoutAShell)
{
  EXPECT_EQ(runProgram({"true"}, true), 0);
  EXPECT_EQ(runProgram({"false"}, true), 1);
  EXPECT_EQ(runProgram({"sh", "-c", "exit 7"}, true), 7);
  EXPECT_EQ(runProgram({"/nonexistent/program"}, true), -1);
  EXPECT_EQ(runProgram({}, true), -1);
  // An argument with quotes and spaces arrives as one argument.
  TempDir d;
  const std::string odd = d.file("it's a \"file\"");
  EXPECT_EQ(runProgram({"touch", odd}, true), 0);
  EXPECT_TRUE(fs::exists(odd));
}

TEST(Plots, AMissingScriptIsALoggedSkip)
{
  PlotSearch s;
  s.explicit_script = "/nonexistent/plot_results.py";
  std::ostringstream log;
  EXPECT_FALSE(makePlots("/tmp", s, log));
  EXPECT_NE(log.str().find("plots skipped"), std::string::npos) << log.str();
}

TEST(Plots, AFailingScriptIsALoggedWarning)
{
  TempDir d;
  writeText(d.file("fail.py"), "import sys\nsys.exit(3)\n");
  PlotSearch s;
  s.explicit_script = d.file("fail.py");
  std::ostringstream log;
  EXPECT_FALSE(makePlots(d.path(), s, log));
  // Without matplotlib the probe skips first; either way nothing throws and the log says why.
  const std::string text = log.str();
  EXPECT_TRUE(text.find("plot script failed (exit 3)") != std::string::npos ||
              text.find("plots skipped") != std::string::npos)
      << text;
}
