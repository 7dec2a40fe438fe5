// SPDX-License-Identifier: BSD-3-Clause
// End to end: ajl_eval's evalMain on the bundled tiny scenario (runs, shards, merges, sweeps, exit codes).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/eval_command_line.h"
#include "active_jammer_localization/evaluation/iterations_csv.h"
#include "active_jammer_localization/evaluation/metrics.h"
#include "test_support.h"

using namespace active_jammer_localization::evaluation;
namespace fs = std::filesystem;
using ajl_test_support::readText;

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

std::vector<std::string> baseArgs(const std::string& out)
{
  return {"--scenario", kTiny, "--methods", "aucb,ris", "--trials", "4", "--iterations", "25", "--seed", "7",
          "--no-plots", "--no-progress", "--out", out};
}
}  // namespace

TEST(Evaluation, BadFlagsAndUnreadableInputsExitWithTwoAndNameTheCulprit)
{
  std::string err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--bogus"}, &err), 2);
  EXPECT_NE(err.find("--bogus"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--trials", "many"}, &err), 2);
  EXPECT_NE(err.find("--trials"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--trials", "0"}, &err), 2);
  EXPECT_NE(err.find("--trials must be >= 1"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--methods", "aucb,teleport"}, &err), 2);
  EXPECT_NE(err.find("teleport"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--shard", "3/2"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--profile", "fast"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--lambda-info", "5"}, &err), 2);
  EXPECT_EQ(run({"--scenario", kTiny}, &err), 2);  // no --out
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", "/nonexistent/scenario", "--out", tempDir("bad"), "--no-plots"}, &err), 2);
  EXPECT_NE(err.find("/nonexistent/scenario"), std::string::npos) << err;
  EXPECT_EQ(run({"--merge", tempDir("bad_merge"), "/nonexistent/run"}, &err), 2);
  EXPECT_NE(err.find("/nonexistent/run"), std::string::npos) << err;
  EXPECT_EQ(run({"--scenario", kTiny, "--out", tempDir("bad"), "--trials", "2", "--shard", "3/3", "--no-plots"},
                &err),
            2);  // a shard without trials
  EXPECT_NE(err.find("no trials"), std::string::npos) << err;
  EXPECT_EQ(run({"--help"}), 0);
}

TEST(Evaluation, AScenarioWithoutGroundTruthIsAnInputError)
{
  // The map alone (a robot's own scenario) cannot be evaluated: the message names the file and the key.
  const std::string dir = tempDir("no_truth");
  fs::create_directories(dir);
  fs::copy_file(kTiny + "/heights.csv", dir + "/heights.csv");
  std::string yaml = readText(kTiny + "/scenario.yaml");
  std::string without_jammer;
  std::istringstream lines(yaml);
  bool in_jammer = false;
  for (std::string line; std::getline(lines, line);)
  {
    if (line.rfind("jammer:", 0) == 0)
      in_jammer = true;
    else if (!line.empty() && line[0] != ' ')
      in_jammer = false;
    if (!in_jammer && line.rfind("buildings:", 0) != 0)
      without_jammer += line + "\n";
  }
  fs::copy_file(kTiny + "/field.csv", dir + "/field.csv");
  std::ofstream(dir + "/scenario.yaml") << without_jammer;
  std::string err;
  EXPECT_EQ(run({"--scenario", dir, "--out", tempDir("no_truth_out"), "--no-plots", "--trials", "1"}, &err), 2);
  EXPECT_NE(err.find(dir + "/scenario.yaml"), std::string::npos) << err;
  EXPECT_NE(err.find("'jammer'"), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST(Evaluation, ANoJammerScenarioRunsWithNanErrors)
{
  // jammers: [] is a valid scenario: the loop runs, and there is no true jammer to measure an error against.
  const std::string no_jammer = std::string(AJL_SOURCE_DIR) + "/maps/tiny_no_jammer";
  if (!fs::exists(no_jammer + "/scenario.yaml"))
    GTEST_SKIP() << "maps/tiny_no_jammer is not bundled";
  const std::string out = tempDir("no_jammer");
  ASSERT_EQ(run({"--scenario", no_jammer, "--methods", "ris", "--trials", "1", "--iterations", "2", "--no-plots",
                 "--no-progress", "--out", out}),
            0);
  const auto rows = readIterations(out + "/iterations.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const IterationRow& r : rows)
  {
    EXPECT_TRUE(std::isnan(r.boe_m));
    EXPECT_TRUE(std::isnan(r.sme_m));
    EXPECT_EQ(r.n_samples, 35 + 2 * r.iteration);
  }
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
  for (const char* f : {"iterations.csv", "summary.csv", "table.md", "timing.md"})
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
  EXPECT_EQ(withoutTiming(a + "/iterations.csv"), withoutTiming(b + "/iterations.csv"));
  EXPECT_EQ(readText(a + "/summary.csv"), readText(b + "/summary.csv"));
  EXPECT_EQ(readText(a + "/table.md"), readText(b + "/table.md"));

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
  EXPECT_EQ(std::string(readText(a + "/iterations.csv"))
                .rfind("scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms", 0),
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
  EXPECT_EQ(readText(merged + "/summary.csv"), readText(full + "/summary.csv"));
  EXPECT_EQ(readText(merged + "/table.md"), readText(full + "/table.md"));
  // Merging a shard twice is refused.
  std::string err;
  EXPECT_EQ(run({"--merge", tempDir("twice"), s1, s1, "--no-plots"}, &err), 2);
  EXPECT_NE(err.find("duplicate row"), std::string::npos) << err;
}

TEST(Evaluation, KappaSweepLabelsTheMethodsAndWritesTheSweepTable)
{
  const std::string out = tempDir("sweep");
  ASSERT_EQ(run({"--scenario", kTiny, "--methods", "aucb", "--kappa-sweep", "0.5,5", "--at-iteration", "3",
                 "--trials", "2", "--seed", "2", "--no-plots", "--no-progress", "--out", out}),
            0);
  const auto rows = readIterations(out + "/iterations.csv");
  ASSERT_EQ(rows.size(), 2u * 2u * 4u);  // kappas x trials x (iterations + 1)
  for (const IterationRow& r : rows)
  {
    EXPECT_TRUE(r.method == "aucb@kappa=0.5" || r.method == "aucb@kappa=5") << r.method;
    EXPECT_DOUBLE_EQ(r.kappa, r.method == "aucb@kappa=5" ? 5.0 : 0.5);
  }
  const std::string sweep = readText(out + "/kappa_sweep.csv");
  EXPECT_EQ(sweep.rfind("scenario,method,kappa,iteration,metric,median,q25,q75\n", 0), 0u) << sweep;
  EXPECT_NE(sweep.find("tiny_canyon,aucb,0.5,3,boe_m,"), std::string::npos) << sweep;
  EXPECT_NE(sweep.find("tiny_canyon,aucb,5,3,sme_m,"), std::string::npos) << sweep;
}
