// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/iterations_csv.h"
#include "test_support.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;
using ajl_test_support::TempDir;
using ajl_test_support::writeText;

namespace
{
std::string readError(const std::string& path)
{
  return ajl_test_support::errorOf<cli::UsageError>([&] { readIterations(path); });
}
}  // namespace

TEST(IterationsCsv, WriteThenReadGivesTheSameRows)
{
  std::vector<IterationRow> rows(2);
  rows[0].scenario = "a";
  rows[0].method = "rm";
  rows[0].iteration = 0;
  rows[0].sme_m = 10.5;
  rows[1].scenario = "a";
  rows[1].method = "rm";
  rows[1].iteration = 1;
  rows[1].n_samples = 37;
  rows[1].boe_m = 3.25;
  rows[1].kappa = 2.0;
  TempDir d;
  std::ostringstream text;
  writeIterations(text, rows);
  writeText(d.file("it.csv"), text.str());
  const std::vector<IterationRow> back = readIterations(d.file("it.csv"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].sme_m, 10.5);
  EXPECT_EQ(back[1].n_samples, 37);
  EXPECT_DOUBLE_EQ(back[1].boe_m, 3.25);
  EXPECT_DOUBLE_EQ(back[1].kappa, 2.0);
  std::ostringstream again;
  writeIterations(again, back);
  EXPECT_EQ(again.str(), text.str());
}

TEST(IterationsCsv, ColumnsAreFoundByNameAndExtrasMayBeAbsent)
{
  TempDir d;
  // Contract columns only, in another order, plus a column this version does not know.
  writeText(d.file("it.csv"), "method,scenario,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms,future\r\n"
                              "ris,town,2,5,45,1.5,2.5,0,3.0,x\r\n\r\n");
  const std::vector<IterationRow> rows = readIterations(d.file("it.csv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].scenario, "town");
  EXPECT_EQ(rows[0].method, "ris");
  EXPECT_EQ(rows[0].trial, 2);
  EXPECT_DOUBLE_EQ(rows[0].boe_m, 2.5);
  EXPECT_TRUE(std::isnan(rows[0].theta_m));
  EXPECT_EQ(rows[0].exploit, 0);
  // A file of an older version, without the multi-jammer columns: NaN, no found list.
  EXPECT_TRUE(std::isnan(rows[0].n_jammers));
  EXPECT_TRUE(std::isnan(rows[0].ospa_m));
  EXPECT_FALSE(rows[0].found_ids.has_value());
}

TEST(IterationsCsv, BadFilesNameFileAndLine)
{
  TempDir d;
  EXPECT_NE(readError(d.file("none.csv")).find("none.csv: cannot read"), std::string::npos);
  writeText(d.file("empty.csv"), "");
  EXPECT_NE(readError(d.file("empty.csv")).find("empty.csv:1: empty file"), std::string::npos);
  writeText(d.file("nocol.csv"), "scenario,method,trial,iteration,n_samples,sme_m,path_m,wall_ms\n");
  EXPECT_NE(readError(d.file("nocol.csv")).find("nocol.csv:1: missing column 'boe_m'"), std::string::npos);
  const std::string header = "scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms\n";
  writeText(d.file("short.csv"), header + "a,rm,0,0,35,1,2,0,1\na,rm,0,1,37,1,2\n");
  EXPECT_NE(readError(d.file("short.csv")).find("short.csv:3: expected 9 columns, got 7"), std::string::npos);
  writeText(d.file("bad.csv"), header + "a,rm,0,0,35,1,two,0,1\n");
  EXPECT_NE(readError(d.file("bad.csv")).find("bad.csv:2 column boe_m"), std::string::npos)
      << readError(d.file("bad.csv"));
}
