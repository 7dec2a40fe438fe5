// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/summary.h"
#include "evaluation/eval_test_rows.h"

using namespace active_jammer_localization::evaluation;
using ajl_eval_test::row;
using ajl_eval_test::sampleRows;

TEST(Summary, RunOrderIsFirstAppearance)
{
  const RunOrder order(sampleRows());
  EXPECT_EQ(order.scenarios(), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(order.methods(), (std::vector<std::string>{"aucb", "ris"}));
  EXPECT_EQ(order.scenario("a"), 1);
  EXPECT_EQ(order.method("rm"), 2);  // absent: one past the end
}

TEST(Summary, QuantilesOverTrialsPerScenarioMethodAndIteration)
{
  const std::vector<IterationRow> rows = sampleRows();
  const RunOrder order(rows);
  const Summary s = summarize(rows, order);
  // Iteration 1: boe over trials = {1, 2, 3}, sme = {2, 4, 6}.
  const auto& at1 = s.at(SummaryKey{0, 1, 1});
  EXPECT_DOUBLE_EQ(at1.at("boe_m").median, 2.0);
  EXPECT_DOUBLE_EQ(at1.at("boe_m").q25, 1.5);
  EXPECT_DOUBLE_EQ(at1.at("sme_m").q75, 5.0);
  EXPECT_EQ(at1.at("theta_m").count, 0);  // NaN everywhere
  std::ostringstream csv;
  writeSummaryCsv(csv, s, order);
  const std::string text = csv.str();
  EXPECT_EQ(text.rfind("scenario,method,iteration,metric,median,q25,q75\nb,aucb,0,sme_m,2.0000,1.0000,3.0000\n", 0), 0u)
      << text;
  EXPECT_NE(text.find("a,ris,1,boe_m,2.0000,1.5000,2.5000\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("theta_m"), std::string::npos);  // no finite value: left out
}

TEST(Summary, KappaSweepLabels)
{
  EXPECT_EQ(kappaSweepLabel("aucb", 0.5), "aucb@kappa=0.5");
  EXPECT_EQ(methodOfLabel("aucb@kappa=0.5"), "aucb");
  EXPECT_EQ(methodOfLabel("rm"), "rm");
  EXPECT_FALSE(isKappaSweep(RunOrder(sampleRows())));
  std::vector<IterationRow> rows;
  for (double k : {0.5, 5.0})
    for (int t = 0; t < 2; ++t)
      for (int it = 0; it < 3; ++it)
        rows.push_back(row("town", kappaSweepLabel("aucb", k), t, it, k + t, 1.0));
  const RunOrder order(rows);
  EXPECT_TRUE(isKappaSweep(order));
  std::ostringstream csv;
  writeKappaSweepCsv(csv, summarize(rows, order), order, 2);
  EXPECT_EQ(csv.str(),
            "scenario,method,kappa,iteration,metric,median,q25,q75\n"
            "town,aucb,0.5,2,sme_m,1.0000,1.0000,1.0000\n"
            "town,aucb,0.5,2,boe_m,1.0000,0.7500,1.2500\n"
            "town,aucb,5,2,sme_m,1.0000,1.0000,1.0000\n"
            "town,aucb,5,2,boe_m,5.5000,5.2500,5.7500\n");
}

TEST(Summary, MultiJammerMetricsAndTheShareOfTrialsThatFoundAll)
{
  std::vector<IterationRow> rows;
  for (int t = 0; t < 4; ++t)
  {
    IterationRow r = row("two", "aucb", t, 80, 1.0, 1.0);
    r.n_jammers = 2;
    r.n_estimates = t < 3 ? 2 : 1;
    r.found_3m = t < 3 ? 2 : 1;  // three of four trials found both
    r.ospa_m = 2.0 * t;          // 0, 2, 4, 6
    rows.push_back(r);
  }
  rows.push_back(row("old", "aucb", 0, 80, 1.0, 1.0));  // an older file's row: no multi-jammer columns
  const RunOrder order(rows);
  const Summary s = summarize(rows, order);
  const auto& two = s.at(SummaryKey{0, 0, 80});
  EXPECT_DOUBLE_EQ(two.at("ospa_m").median, 3.0);
  EXPECT_DOUBLE_EQ(two.at("ospa_m").q25, 1.5);
  EXPECT_DOUBLE_EQ(two.at("n_estimates").q25, 1.75);
  EXPECT_DOUBLE_EQ(two.at("found_all").median, 0.75);
  EXPECT_EQ(two.at("found_all").count, 4);
  EXPECT_TRUE(std::isnan(two.at("found_all").q25));
  EXPECT_EQ(s.at(SummaryKey{1, 0, 80}).at("found_all").count, 0);
  std::ostringstream csv;
  writeSummaryCsv(csv, s, order);
  const std::string text = csv.str();
  EXPECT_NE(text.find("two,aucb,80,ospa_m,3.0000,1.5000,4.5000\n"), std::string::npos) << text;
  EXPECT_NE(text.find("two,aucb,80,found_all,0.7500,nan,nan\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("old,aucb,80,ospa_m"), std::string::npos) << text;
  EXPECT_EQ(text.find("old,aucb,80,found_all"), std::string::npos) << text;
}
