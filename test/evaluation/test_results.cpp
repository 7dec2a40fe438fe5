// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/iterations_csv.h"
#include "active_jammer_localization/evaluation/results.h"
#include "evaluation/eval_test_rows.h"
#include "test_support.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;
using ajl_eval_test::row;
using ajl_eval_test::sampleRows;
using ajl_test_support::readText;
using ajl_test_support::TempDir;

TEST(Results, CanonicalOrderFollowsFirstAppearanceThenTrialAndIteration)
{
  std::vector<IterationRow> rows = sampleRows();
  std::reverse(rows.begin() + 1, rows.end());  // keep the first row: it fixes scenario "b" and method "aucb" first
  const std::vector<IterationRow> sorted = canonicalRows(rows);
  ASSERT_EQ(sorted.size(), rows.size());
  EXPECT_EQ(sorted.front().scenario, "b");
  EXPECT_EQ(sorted.back().scenario, "a");
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].scenario == sorted[i - 1].scenario && sorted[i].method == sorted[i - 1].method)
    {
      EXPECT_LE(std::make_pair(sorted[i - 1].trial, sorted[i - 1].iteration),
                std::make_pair(sorted[i].trial, sorted[i].iteration));
    }
  rows.push_back(rows[3]);
  EXPECT_THROW(canonicalRows(rows), cli::UsageError);
}

TEST(Results, WritesTheResultFilesAndASecondTableAtIteration30)
{
  std::vector<IterationRow> rows;
  for (int t = 0; t < 2; ++t)
    for (int it = 0; it <= 40; ++it)
      rows.push_back(row("town", "aucb", t, it, 40.0 - it, 1.0));
  TempDir d;
  const std::string out = d.file("run");
  writeResults(out, rows);
  EXPECT_EQ(readIterations(out + "/iterations.csv").size(), rows.size());
  const std::string table = readText(out + "/table.md");
  EXPECT_NE(table.find("iteration 40\n"), std::string::npos) << table;
  EXPECT_NE(table.find("iteration 30\n"), std::string::npos) << table;
  EXPECT_NE(readText(out + "/summary.csv").find("town,aucb,40,boe_m,0.0000,0.0000,0.0000"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/kappa_sweep.csv"));  // not a sweep
}
