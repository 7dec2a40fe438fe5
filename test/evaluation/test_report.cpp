// SPDX-License-Identifier: BSD-3-Clause
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/report.h"
#include "evaluation/eval_test_rows.h"

using namespace active_jammer_localization::evaluation;
using ajl_eval_test::row;
using ajl_eval_test::sampleRows;

TEST(Report, MethodNamesOfThePaper)
{
  EXPECT_EQ(methodDisplayName("ris"), "RIS");
  EXPECT_EQ(methodDisplayName("rm"), "RM");
  EXPECT_EQ(methodDisplayName("aucb_inf"), "A-UCB* (δ=∞)");
  EXPECT_EQ(methodDisplayName("aucb@kappa=0.5"), "A-UCB* kappa=0.5");
  EXPECT_EQ(methodDisplayName("other"), "other");
}

TEST(Report, TableListsRisFirstAndThetaOnlyWhereThereIsOne)
{
  std::vector<IterationRow> rows = sampleRows();
  for (IterationRow& r : rows)
    if (r.scenario == "a" && r.method == "aucb")
      r.theta_m = 7.0;
  const RunOrder order(rows);
  std::ostringstream o;
  writeTable(o, summarize(rows, order), order, 1, 3);
  const std::string t = o.str();
  EXPECT_EQ(t.rfind("Localisation error [m], median [25%–75%] over 3 trials, iteration 1\n\n", 0), 0u) << t;
  EXPECT_NE(t.find("| Method | b SME | b BOE | a SME | a BOE | a θ |\n|---|---|---|---|---|---|\n"),
            std::string::npos)
      << t;
  EXPECT_LT(t.find("| RIS |"), t.find("| A-UCB* |"));  // paper order, whatever the run's order
  EXPECT_NE(t.find("| A-UCB* | 4.0 [3.0–5.0] | 2.0 [1.5–2.5] | 4.0 [3.0–5.0] | 2.0 [1.5–2.5] | 7.0 [7.0–7.0] |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| RIS | 4.0 [3.0–5.0] | 2.0 [1.5–2.5] | 4.0 [3.0–5.0] | 2.0 [1.5–2.5] | – |"),
            std::string::npos)
      << t;
}

TEST(Report, TimingGivesStageMediansAndShares)
{
  const std::vector<IterationRow> rows = sampleRows();
  std::ostringstream o;
  writeTiming(o, rows, RunOrder(rows), 12.34, 2);
  const std::string t = o.str();
  // wall 2 ms; stages 1 / 0.5 / 0.25 / 0.25 ms = 50 / 25 / 12.5 / 12.5 %; trial total 2 x 2 ms = 0.004 s.
  EXPECT_NE(t.find("| b | aucb | 2.0 [2.0–2.0] | 1.0 | 0.5 | 0.2 | 0.2 | 2.0 | 0.00 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| a | ris | 50.0 | 25.0 | 12.5 | 12.5 | 2.0 |"), std::string::npos) << t;
  EXPECT_NE(t.find("Run wall time: 12.3 s with --jobs 2."), std::string::npos) << t;
  std::ostringstream merged;
  writeTiming(merged, rows, RunOrder(rows), 0.0, 1);
  EXPECT_EQ(merged.str().find("Run wall time"), std::string::npos);
}

namespace
{
/** Two trials on a two-jammer scenario: trial 0 finds jammer 1 at iteration 1 and both at 2; trial 1 only jammer 0,
 *  at iteration 2. */
std::vector<IterationRow> twoJammerRows()
{
  std::vector<IterationRow> rows;
  const std::vector<std::vector<std::vector<int>>> found{{{}, {1}, {0, 1}}, {{}, {}, {0}}};
  for (int t = 0; t < 2; ++t)
    for (int it = 0; it < 3; ++it)
    {
      IterationRow r = row("pair", "aucb", t, it, 5.0, 5.0);
      r.n_jammers = 2;
      r.found_ids = found[t][it];
      r.found_3m = static_cast<double>(found[t][it].size());
      r.n_estimates = r.found_3m;
      r.ospa_m = 20.0 - 10.0 * r.found_3m;
      rows.push_back(r);
    }
  return rows;
}
}  // namespace

TEST(Report, SetTableGivesOspaAndTheShareThatFoundAll)
{
  const std::vector<IterationRow> rows = twoJammerRows();
  EXPECT_TRUE(hasSetColumns(rows));
  EXPECT_FALSE(hasSetColumns(sampleRows()));
  const RunOrder order(rows);
  std::ostringstream o;
  writeSetTable(o, rows, summarize(rows, order), order, 2, 2);
  const std::string t = o.str();
  EXPECT_EQ(t.rfind("Several jammers, iteration 2, 2 trials:", 0), 0u) << t;
  // Iteration 2: found_3m {2, 1}, OSPA {0, 10}; one of two trials found both.
  EXPECT_NE(t.find("| pair | 2 | A-UCB* | 1.5 [1.2–1.8] | 5.0 [2.5–7.5] | 1.5 [1.2–1.8] | 50 % |"), std::string::npos)
      << t;
}

TEST(Report, FirstFoundIterationPerJammer)
{
  const std::vector<IterationRow> rows = twoJammerRows();
  std::ostringstream o;
  writeFirstFound(o, rows, RunOrder(rows));
  const std::string t = o.str();
  EXPECT_NE(t.find("| pair | A-UCB* | 0 | 2 / 2 | 2 [2–2] |"), std::string::npos) << t;
  EXPECT_NE(t.find("| pair | A-UCB* | 1 | 1 / 2 | 1 [1–1] |"), std::string::npos) << t;
}
