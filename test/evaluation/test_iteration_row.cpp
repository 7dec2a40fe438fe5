// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/iteration_row.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;

TEST(IterationRow, TheContractsNineColumnsComeFirst)
{
  EXPECT_EQ(iterationsHeader().rfind("scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms,", 0), 0u);
  const auto& columns = iterationColumns();
  for (std::size_t c = 0; c < columns.size(); ++c)
    EXPECT_EQ(columns[c].required, c < 9) << columns[c].name;
}

TEST(IterationRow, ColumnsWriteAndReadBack)
{
  IterationRow r;
  r.scenario = "town";
  r.method = "aucb@kappa=0.5";
  r.trial = 3;
  r.iteration = 12;
  r.n_samples = 59;
  r.sme_m = 2.82842712;
  r.boe_m = std::numeric_limits<double>::quiet_NaN();
  r.path_m = 100.0;
  r.wall_ms = 12.34567;
  r.theta_m = -0.00001;  // prints as 0.0000, not -0.0000
  r.kappa = 0.5;
  r.region_m = std::numeric_limits<double>::infinity();
  r.exploit = 2;
  r.stop = 1;
  r.n_jammers = 3;
  r.n_estimates = 2;
  r.ospa_m = 7.123456;
  r.found_3m = 2;
  r.found_ids = std::vector<int>{0, 2};
  r.robots = 3;
  r.path_max_m = 40.123456;
  IterationRow back;
  std::string line;
  for (const IterationColumn& c : iterationColumns())
  {
    const std::string text = c.write(r);
    line += text + ",";
    c.read(back, text, "test");
  }
  EXPECT_EQ(line.substr(0, line.find(",nan,nan,nan,nan,")),
            "town,aucb@kappa=0.5,3,12,59,2.8284,nan,100.0000,12.346,3,2,7.1235,2,3,40.1235,0.0000,0.5,inf,2,1");
  EXPECT_EQ(line.substr(line.size() - 5), ",0+2,");  // found_ids, the last column
  EXPECT_DOUBLE_EQ(back.n_jammers, 3.0);
  EXPECT_DOUBLE_EQ(back.ospa_m, 7.1235);
  EXPECT_DOUBLE_EQ(back.found_3m, 2.0);
  EXPECT_DOUBLE_EQ(back.robots, 3.0);
  EXPECT_DOUBLE_EQ(back.path_max_m, 40.1235);
  ASSERT_TRUE(back.found_ids.has_value());
  EXPECT_EQ(*back.found_ids, (std::vector<int>{0, 2}));
  EXPECT_EQ(back.scenario, "town");
  EXPECT_EQ(back.method, "aucb@kappa=0.5");
  EXPECT_EQ(back.trial, 3);
  EXPECT_EQ(back.n_samples, 59);
  EXPECT_DOUBLE_EQ(back.sme_m, 2.8284);
  EXPECT_TRUE(std::isnan(back.boe_m));
  EXPECT_TRUE(std::isinf(back.region_m));
  EXPECT_EQ(back.exploit, 2);
  EXPECT_TRUE(std::isnan(back.plan_ms));
}

TEST(IterationRow, MalformedCellsAreUsageErrorsNamingWhere)
{
  IterationRow r;
  const auto& columns = iterationColumns();
  try
  {
    columns[2].read(r, "2.5", "f.csv:7 column trial");  // trial: an integer
    ADD_FAILURE() << "no error";
  }
  catch (const cli::UsageError& e)
  {
    EXPECT_NE(std::string(e.what()).find("f.csv:7 column trial"), std::string::npos) << e.what();
  }
  EXPECT_THROW(columns[5].read(r, "abc", "f.csv:7 column sme_m"), cli::UsageError);
  EXPECT_THROW(columns[2].read(r, "nan", "f.csv:7 column trial"), cli::UsageError);
}

TEST(IterationRow, MultiJammerAndTeamColumnsFollowTheNineAndReadBackAbsent)
{
  EXPECT_EQ(iterationsHeader().rfind("scenario,method,trial,iteration,n_samples,sme_m,boe_m,path_m,wall_ms,"
                                     "n_jammers,n_estimates,ospa_m,found_3m,robots,path_max_m,theta_m,",
                                     0),
            0u)
      << iterationsHeader();
  const IterationRow none;  // as read from a file without the columns
  for (const IterationColumn& c : iterationColumns())
    if (c.name == "n_jammers" || c.name == "ospa_m" || c.name == "found_3m" || c.name == "found_ids" ||
        c.name == "robots" || c.name == "path_max_m")
      EXPECT_EQ(c.write(none), "nan") << c.name;
  EXPECT_EQ(foundIdsText(std::vector<int>{}), "none");
  EXPECT_EQ(foundIdsText(std::vector<int>{1}), "1");
  EXPECT_EQ(parseFoundIds("none", "w"), std::vector<int>{});
  EXPECT_EQ(parseFoundIds("3+0", "w"), (std::vector<int>{3, 0}));
  EXPECT_FALSE(parseFoundIds("nan", "w").has_value());
  for (const char* bad : {"", "1+", "+1", "a", "1;2", "-1", "1++2"})
    EXPECT_THROW(parseFoundIds(bad, "f.csv:3 column found_ids"), cli::UsageError) << bad;
  IterationRow r;
  for (const IterationColumn& c : iterationColumns())
    if (c.name == "n_estimates")
    {
      EXPECT_THROW(c.read(r, "1.5", "w"), cli::UsageError);
      EXPECT_THROW(c.read(r, "-1", "w"), cli::UsageError);
      c.read(r, "nan", "w");
      EXPECT_TRUE(std::isnan(r.n_estimates));
    }
}

TEST(IterationRow, FixedTextAndRounding)
{
  EXPECT_EQ(formatFixed(1.23456, 4), "1.2346");
  EXPECT_EQ(formatFixed(-0.00004, 4), "0.0000");
  EXPECT_EQ(formatFixed(-1.5, 1), "-1.5");
  EXPECT_EQ(formatFixed(std::nan(""), 3), "nan");
  EXPECT_EQ(formatFixed(-std::numeric_limits<double>::infinity(), 3), "-inf");
  EXPECT_DOUBLE_EQ(roundFixed(1.23456, 3), 1.235);
  EXPECT_TRUE(std::isnan(roundFixed(std::nan(""), 3)));
  EXPECT_EQ(kappaText(0.5), "0.5");
  EXPECT_EQ(kappaText(2.0), "2");
  EXPECT_EQ(kappaText(0.1), "0.1");
}
