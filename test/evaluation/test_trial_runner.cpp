// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <memory>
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

TEST(TrialRunner, PathSensingReadsAlongTheDrivenPath)
{
  // One reading per cell step (8-connected steps are 2 or 2.83 m on tiny_canyon), or one every 1 m: more readings
  // than waypoints, growing with the distance driven; RIS does not drive and keeps b_n per iteration.
  Sensing per_cell;
  per_cell.mode = SensingMode::kPath;
  Sensing per_metre = per_cell;
  per_metre.reading_spacing_m = 1.0;
  const localization::LocalizerParams p = localization::bestProfile();
  const std::vector<IterationRow> wp = TrialRunner(tiny(), p, 4, 5).run(task("aucb", 1));
  const std::vector<IterationRow> cell = TrialRunner(tiny(), p, 4, 5, per_cell).run(task("aucb", 1));
  const std::vector<IterationRow> metre = TrialRunner(tiny(), p, 4, 5, per_metre).run(task("aucb", 1));
  ASSERT_EQ(cell.size(), 6u);
  ASSERT_EQ(metre.size(), 6u);
  EXPECT_EQ(cell[0].n_samples, wp[0].n_samples);  // D0 is the same
  EXPECT_GT(cell.back().n_samples, wp.back().n_samples);
  const double res = tiny().world.geometry().resolution;
  for (std::size_t n = 1; n < metre.size(); ++n)
  {
    const double driven = metre[n].path_m - metre[n - 1].path_m;
    const long read = metre[n].n_samples - metre[n - 1].n_samples;
    EXPECT_NEAR(static_cast<double>(read), driven, 1.0) << "iteration " << n;  // one per metre, carried over
    const long steps = cell[n].n_samples - cell[n - 1].n_samples;
    EXPECT_LE(static_cast<double>(steps), (cell[n].path_m - cell[n - 1].path_m) / res + 1e-9);
  }
  const std::vector<IterationRow> ris = TrialRunner(tiny(), p, 4, 3, per_cell).run(task("ris", 1));
  EXPECT_EQ(ris.back().n_samples, 35 + 2 * 3);
}

TEST(TrialRunner, Ar1ReceiverNoiseIsSeededAndChangesOnlyTheAgentsReadings)
{
  Sensing ar1;
  ar1.noise.model = field::NoiseModel::kAr1;
  const localization::LocalizerParams p = localization::bestProfile();
  const TrialRunner runner(tiny(), p, 6, 4, ar1);
  const std::vector<IterationRow> a = runner.run(task("aucb", 0)), b = runner.run(task("aucb", 0));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t n = 0; n < a.size(); ++n)
  {
    EXPECT_EQ(a[n].boe_m, b[n].boe_m);
    EXPECT_EQ(a[n].sme_m, b[n].sme_m);
  }
  // The default Sensing is the paper's: waypoints, iid noise.
  const std::vector<IterationRow> iid = TrialRunner(tiny(), p, 6, 4).run(task("aucb", 0));
  const std::vector<IterationRow> same = TrialRunner(tiny(), p, 6, 4, Sensing()).run(task("aucb", 0));
  for (std::size_t n = 0; n < iid.size(); ++n)
  {
    EXPECT_EQ(iid[n].boe_m, same[n].boe_m);
    EXPECT_EQ(iid[n].n_samples, a[n].n_samples);
  }
  Sensing bad;
  bad.noise.rho = 1.0;
  EXPECT_THROW(TrialRunner(tiny(), p, 6, 4, bad), std::invalid_argument);
}

TEST(TrialRunner, MultiJammerColumnsOnOneJammerAndOnNone)
{
  // One jammer: every row counts it; the estimates are 0..max_jammers and OSPA is in [0, 20]; found_3m agrees
  // with the first estimate's BOE error when that is the only estimate.
  const TrialRunner one(tiny(), localization::bestProfile(), 5, 10);
  for (const IterationRow& r : one.run(task("aucb", 1)))
  {
    EXPECT_EQ(r.n_jammers, 1.0);
    EXPECT_GE(r.n_estimates, 0.0);
    EXPECT_LE(r.n_estimates, 4.0);
    EXPECT_GE(r.ospa_m, 0.0);
    EXPECT_LE(r.ospa_m, 20.0);
    ASSERT_TRUE(r.found_ids.has_value());
    EXPECT_EQ(r.found_3m, static_cast<double>(r.found_ids->size()));
    if (r.n_estimates == 1.0)
    {
      EXPECT_NEAR(r.ospa_m, std::min(r.boe_m, 20.0), 1e-4);
      EXPECT_EQ(r.found_3m, r.boe_m <= 3.0 ? 1.0 : 0.0);
    }
  }
  // No jammer (every free cell at the floor): no estimate, OSPA 0, in every row; boe_m has no jammer to measure to.
  const std::unique_ptr<EvalScenario> none =
      EvalScenario::load(std::string(AJL_SOURCE_DIR) + "/maps/tiny_no_jammer", std::nullopt);
  const TrialRunner empty(*none, localization::bestProfile(), 5, 3);
  for (const char* method : {"aucb", "ris"})
    for (const IterationRow& r : empty.run(task(method, 0)))
    {
      EXPECT_EQ(r.n_jammers, 0.0);
      EXPECT_EQ(r.n_estimates, 0.0) << method << " iteration " << r.iteration;
      EXPECT_EQ(r.ospa_m, 0.0);
      EXPECT_EQ(r.found_3m, 0.0);
      EXPECT_TRUE(std::isnan(r.boe_m));
    }
}

TEST(TrialRunner, ATeamReadsForEveryRobotAndOneRobotIsTheLoneRobot)
{
  const localization::LocalizerParams p = localization::bestProfile();
  const std::vector<IterationRow> lone = TrialRunner(tiny(), p, 7, 4).run(task("aucb", 1));
  Team one;
  one.robots = 1;
  const std::vector<IterationRow> same = TrialRunner(tiny(), p, 7, 4, Sensing(), one).run(task("aucb", 1));
  ASSERT_EQ(same.size(), lone.size());
  for (std::size_t n = 0; n < lone.size(); ++n)
  {
    EXPECT_EQ(same[n].boe_m, lone[n].boe_m);
    EXPECT_EQ(same[n].sme_m, lone[n].sme_m);
    EXPECT_EQ(same[n].path_m, lone[n].path_m);
    EXPECT_EQ(same[n].path_max_m, lone[n].path_m);  // one robot: the longest path is its path
    EXPECT_EQ(same[n].robots, 1.0);
  }

  for (Coordination c : {Coordination::kCoordinated, Coordination::kIndependent})
  {
    Team three;
    three.robots = 3;
    three.coordination = c;
    for (const std::string method : {"aucb", "rm", "ris"})
    {
      const std::vector<IterationRow> rows = TrialRunner(tiny(), p, 7, 4, Sensing(), three).run(task(method, 1));
      ASSERT_EQ(rows.size(), 5u);
      for (std::size_t n = 0; n < rows.size(); ++n)
      {
        EXPECT_EQ(rows[n].n_samples, 35 + 3 * 2 * static_cast<long>(n)) << method;  // b_n = 2 per robot
        EXPECT_EQ(rows[n].robots, 3.0);
        EXPECT_LE(rows[n].path_max_m, rows[n].path_m + 1e-9) << method;
        if (n > 0 && method != "ris")
        {
          EXPECT_GT(rows[n].path_m, rows[n - 1].path_m) << method;
          // three robots drive, the longest of them at least a third of the sum
          EXPECT_GE(rows[n].path_max_m - rows[n - 1].path_max_m,
                    (rows[n].path_m - rows[n - 1].path_m) / 3.0 - 1e-9) << method;
        }
      }
    }
  }
  // Path sensing: every robot reads along its own path.
  Team two;
  two.robots = 2;
  Sensing per_cell;
  per_cell.mode = SensingMode::kPath;
  const std::vector<IterationRow> lone_path = TrialRunner(tiny(), p, 7, 3, per_cell).run(task("aucb", 1));
  const std::vector<IterationRow> team_path = TrialRunner(tiny(), p, 7, 3, per_cell, two).run(task("aucb", 1));
  EXPECT_GT(team_path.back().n_samples, lone_path.back().n_samples);
  EXPECT_GT(team_path.back().path_m, team_path.back().path_max_m);

  Team none;
  none.robots = 0;
  EXPECT_THROW(TrialRunner(tiny(), p, 7, 4, Sensing(), none), std::invalid_argument);
  Team crowd;
  crowd.robots = static_cast<int>(tiny().world.feasibleSet().size()) + 1;
  EXPECT_THROW(TrialRunner(tiny(), p, 7, 4, Sensing(), crowd), std::invalid_argument);
}
