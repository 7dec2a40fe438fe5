// SPDX-License-Identifier: BSD-3-Clause
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/evaluation.h"
#include "active_jammer_localization/localization/metrics.h"

using namespace active_jammer_localization::localization;
namespace fs = std::filesystem;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";

std::string tempDir(const std::string& name)
{
  const fs::path p = fs::temp_directory_path() / ("ajl_eval_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p.string();
}

int run(const std::vector<std::string>& args, std::string* err_text = nullptr)
{
  std::ostringstream out, err;
  const int rc = evalMain(args, out, err);
  if (err_text)
    *err_text = err.str();
  return rc;
}

/** @brief The file with the timing columns (*_ms) removed: everything else must be reproducible. */
std::string withoutTiming(const std::string& path)
{
  std::ifstream in(path);
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line))
  {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      f.push_back(c);
    if (header)
    {
      for (const std::string& name : f)
        keep.push_back(name.size() < 3 || name.substr(name.size() - 3) != "_ms");
      header = false;
    }
    for (std::size_t i = 0; i < f.size(); ++i)
      if (i < keep.size() && keep[i])
        out += f[i] + ",";
    out += "\n";
  }
  return out;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> baseArgs(const std::string& out)
{
  return {"--scenario", kTiny, "--methods", "aucb,ris", "--trials", "4", "--iterations", "25", "--seed", "7",
          "--no-plots", "--no-progress", "--out", out};
}
}  // namespace

TEST(Evaluation, BadFlagsAndUnreadableScenariosExitNonZero)
{
  std::string err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--bogus"}, &err), 2);
  EXPECT_NE(err.find("--bogus"), std::string::npos);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--trials", "many"}, &err), 2);
  EXPECT_NE(err.find("--trials"), std::string::npos);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--methods", "aucb,teleport"}, &err), 2);
  EXPECT_NE(err.find("teleport"), std::string::npos);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--shard", "3/2"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--profile", "fast"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--lambda-info", "5"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny}, &err), 2);  // no --out
  EXPECT_NE(err.find("--out"), std::string::npos);
  EXPECT_EQ(run({"--scenario", "/nonexistent/scenario", "--out", tempDir("bad"), "--no-plots"}, &err), 2);
  EXPECT_NE(err.find("/nonexistent/scenario"), std::string::npos);
  EXPECT_EQ(run({"--merge", tempDir("bad_merge"), "/nonexistent/run"}, &err), 2);
  EXPECT_EQ(run({"--help"}), 0);
}

TEST(Evaluation, ParsesProfilesAndOverrides)
{
  const EvalOptions paper = parseEvalArgs({"--scenario", "x", "--out", "o", "--profile", "paper"});
  EXPECT_EQ(paper.params.mean, MeanKind::Zero);
  EXPECT_EQ(paper.params.refit_every, 1);
  const EvalOptions best = parseEvalArgs({"--scenario", "x", "--out", "o", "--mean", "zero", "--exploit", "off",
                                          "--kappa", "1.5", "--delta", "inf", "--shard", "2/3", "--jobs", "2"});
  EXPECT_EQ(best.profile, "best");
  EXPECT_EQ(best.params.mean, MeanKind::Zero);
  EXPECT_FALSE(best.params.exploit);
  EXPECT_TRUE(best.params.floor_noise);
  EXPECT_DOUBLE_EQ(best.params.kappa, 1.5);
  EXPECT_TRUE(std::isinf(best.params.budget_steps));
  EXPECT_EQ(best.shard_index, 2);
  EXPECT_EQ(best.shard_count, 3);
  EXPECT_EQ(best.jobs, 2);
}

TEST(Evaluation, SeededRunOnTinyScenarioIsReproducibleAndFindsTheJammer)
{
  const std::string a = tempDir("jobs1"), b = tempDir("jobs2");
  auto args1 = baseArgs(a);
  args1.insert(args1.end(), {"--jobs", "1"});
  auto args2 = baseArgs(b);
  args2.insert(args2.end(), {"--jobs", "2"});
  ASSERT_EQ(run(args1), 0);
  ASSERT_EQ(run(args2), 0);
  for (const char* f : {"iterations.csv", "summary.csv", "table.md"})
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
  EXPECT_EQ(withoutTiming(a + "/iterations.csv"), withoutTiming(b + "/iterations.csv"));
  EXPECT_EQ(slurp(a + "/summary.csv"), slurp(b + "/summary.csv"));
  EXPECT_EQ(slurp(a + "/table.md"), slurp(b + "/table.md"));

  const auto rows = readIterations(a + "/iterations.csv");
  ASSERT_EQ(rows.size(), 2u * 4u * 26u);
  std::vector<double> final_boe;
  for (const IterationRow& r : rows)
  {
    EXPECT_EQ(r.n_samples, 35 + 2 * r.iteration);
    if (r.method == "aucb" && r.iteration == 25)
      final_boe.push_back(r.boe_m);
  }
  ASSERT_EQ(final_boe.size(), 4u);
  // A-UCB* ends within a few cells (2 m each) of the jammer.
  EXPECT_LE(quantile(final_boe, 0.5), 3 * 2.0 * std::sqrt(2.0));
  EXPECT_EQ(std::string(slurp(a + "/iterations.csv")).rfind(
                "scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms", 0),
            0u);
}

TEST(Evaluation, MergedShardsEqualTheUnshardedRun)
{
  const std::string full = tempDir("full"), s1 = tempDir("s1"), s2 = tempDir("s2"), merged = tempDir("merged");
  ASSERT_EQ(run(baseArgs(full)), 0);
  auto a1 = baseArgs(s1);
  a1.insert(a1.end(), {"--shard", "1/2", "--jobs", "2"});
  auto a2 = baseArgs(s2);
  a2.insert(a2.end(), {"--shard", "2/2"});
  ASSERT_EQ(run(a1), 0);
  ASSERT_EQ(run(a2), 0);
  ASSERT_EQ(run({"--merge", merged, s2, s1, "--no-plots"}), 0);  // input order does not matter
  EXPECT_EQ(withoutTiming(merged + "/iterations.csv"), withoutTiming(full + "/iterations.csv"));
  EXPECT_EQ(slurp(merged + "/summary.csv"), slurp(full + "/summary.csv"));
  EXPECT_EQ(slurp(merged + "/table.md"), slurp(full + "/table.md"));
  // Merging a shard twice is refused.
  EXPECT_NE(run({"--merge", tempDir("twice"), s1, s1, "--no-plots"}), 0);
}
