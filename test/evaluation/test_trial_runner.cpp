// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/trial_runner.h"
#include "active_jammer_localization/localization/localizer_params.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::evaluation;

namespace
{
const std::string kTiny = std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon";

const EvalScenario& tiny()
{
  static const std::unique_ptr<EvalScenario> s = EvalScenario::load(kTiny, std::nullopt);
  return *s;
}

TrialTask task(const std::string& method, int trial)
{
  TrialTask t;
  t.method = method;
  t.label = method;
  t.trial = trial;
  return t;
}
}  // namespace

TEST(TrialRunner, SeedsDependOnRunSeedAndTrialOnly)
{
  EXPECT_EQ(trialSeed(1, 0), trialSeed(1, 0));
  EXPECT_NE(trialSeed(1, 0), trialSeed(1, 1));
  EXPECT_NE(trialSeed(1, 0), trialSeed(2, 0));
  std::mt19937 a = trialStream(trialSeed(1, 0), TrialStream::kNoise);
  std::mt19937 b = trialStream(trialSeed(1, 0), TrialStream::kNoise);
  std::mt19937 c = trialStream(trialSeed(1, 0), TrialStream::kD0);
  const auto x = a();
  EXPECT_EQ(x, b());
  EXPECT_NE(x, c());
}

TEST(TrialRunner, OneRowPerIterationReproducibly)
{
  const TrialRunner runner(tiny(), localization::bestProfile(), 5, 6);
  const std::vector<IterationRow> rows = runner.run(task("aucb", 2));
  ASSERT_EQ(rows.size(), 7u);
  for (std::size_t n = 0; n < rows.size(); ++n)
  {
    EXPECT_EQ(rows[n].iteration, static_cast<int>(n));
    EXPECT_EQ(rows[n].trial, 2);
    EXPECT_EQ(rows[n].scenario, "tiny_canyon");
    EXPECT_EQ(rows[n].n_samples, 35 + 2 * static_cast<long>(n));
    EXPECT_TRUE(std::isfinite(rows[n].boe_m));
    EXPECT_TRUE(std::isfinite(rows[n].sme_m));
    if (n > 0)
    {
      EXPECT_GE(rows[n].path_m, rows[n - 1].path_m);
    }
  }
  EXPECT_DOUBLE_EQ(rows[0].path_m, 0.0);
  const std::vector<IterationRow> again = runner.run(task("aucb", 2));
  for (std::size_t n = 0; n < rows.size(); ++n)
  {
    EXPECT_EQ(again[n].boe_m, rows[n].boe_m);
    EXPECT_EQ(again[n].sme_m, rows[n].sme_m);
    EXPECT_EQ(again[n].path_m, rows[n].path_m);
  }
}

TEST(TrialRunner, EveryMethodOfATrialGetsTheSameD0AndNoise)
{
  // After D0 nothing depends on the method yet: same cells, same noise draws -> the same best reading (BOE).
  const TrialRunner runner(tiny(), localization::bestProfile(), 3, 1);
  const IterationRow aucb = runner.run(task("aucb", 0)).front();
  const IterationRow ris = runner.run(task("ris", 0)).front();
  const IterationRow other_trial = runner.run(task("aucb", 1)).front();
  EXPECT_EQ(aucb.boe_m, ris.boe_m);
  EXPECT_EQ(aucb.n_samples, ris.n_samples);
  EXPECT_NE(aucb.boe_m + aucb.sme_m, other_trial.boe_m + other_trial.sme_m);
}
