// SPDX-License-Identifier: BSD-3-Clause
// Every command-line tool in src/tools/ on the shared command line: a generated --help (exit 0) and an unknown flag
// rejected with exit code 2 and a message naming it. The tools sit next to this test binary in the devel space.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace
{
struct Result
{
  int status = -1;
  std::string output;  // stdout and stderr
};

Result runTool(const std::string& tool, const std::string& args)
{
  const fs::path dir = fs::read_symlink("/proc/self/exe").parent_path();
  const std::string cmd = (dir / tool).string() + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr)
    return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr)
    r.output += buf.data();
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const char* const kTools[] = {"ajl_eval", "ajl_map_info", "ajl_field_compare", "ajl_bench_gp", "ajl_bench_planner",
                              "ajl_gp_floor_study"};
}  // namespace

TEST(Tools, EveryToolPrintsItsGeneratedHelp)
{
  for (const char* tool : kTools)
  {
    const Result r = runTool(tool, "--help");
    EXPECT_EQ(r.status, 0) << tool << ": " << r.output;
    EXPECT_EQ(r.output.rfind(std::string("usage: ") + tool, 0), 0u) << r.output;
    EXPECT_NE(r.output.find("-h [ --help ]"), std::string::npos) << r.output;
  }
}

TEST(Tools, EveryToolRejectsAnUnknownFlagWithExitCodeTwo)
{
  for (const char* tool : kTools)
  {
    const Result r = runTool(tool, "--no-such-flag 1");
    EXPECT_EQ(r.status, 2) << tool << ": " << r.output;
    EXPECT_NE(r.output.find(std::string(tool) + ": error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--no-such-flag"), std::string::npos) << r.output;
  }
}

TEST(Tools, OutOfRangeValuesAndMissingRequiredFlagsExitTwo)
{
  EXPECT_EQ(runTool("ajl_map_info", "").status, 2);                        // --scenario is required
  EXPECT_EQ(runTool("ajl_field_compare", "").status, 2);                   // no directory
  EXPECT_EQ(runTool("ajl_bench_planner", "--queries 0").status, 2);
  EXPECT_EQ(runTool("ajl_bench_planner", "--lambda-len 1 --lambda-info 2").status, 2);  // lambda_len > lambda_info
  EXPECT_EQ(runTool("ajl_bench_gp", "--features a.csv").status, 2);        // --train missing
  EXPECT_EQ(runTool("ajl_gp_floor_study", "--cells c.csv --jammer 1").status, 2);
  EXPECT_EQ(runTool("ajl_map_info", "--scenario x --height-feature round").status, 2);
  // A bad input file is a failure (1), not a usage error.
  EXPECT_EQ(runTool("ajl_map_info", "--scenario /nonexistent/scenario").status, 1);
  // Negative values are values, not flags.
  const Result floor = runTool("ajl_gp_floor_study", "--cells /nonexistent.csv --floor -110");
  EXPECT_EQ(floor.status, 1) << floor.output;
  EXPECT_NE(floor.output.find("/nonexistent.csv: cannot read"), std::string::npos) << floor.output;
}
