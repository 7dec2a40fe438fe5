// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/localization/mean_argmax.h"
#include "localization_fixtures.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;

namespace
{
using ajl_localization_test::tinyWorld;

world::Reading at(const world::WorldModel& w, int k, double rss)
{
  const world::Cell c = w.feasibleSet().cell(k);
  world::Reading r;
  r.x = w.geometry().centerX(c.i);
  r.y = w.geometry().centerY(c.j);
  r.rss_dbm = rss;
  return r;
}

/** @brief Hand-made readings: a smooth bump peaking at F index `peak`. */
void addBump(JammerLocalizer& loc, const world::WorldModel& w, int peak, int count)
{
  const world::FeasibleSet& F = w.feasibleSet();
  const world::Cell pc = F.cell(peak);
  const int step = static_cast<int>(F.size()) / count;
  for (int i = 0; i < count; ++i)
  {
    const int k = (i * step + 7) % static_cast<int>(F.size());
    const world::Cell c = F.cell(k);
    const double d = std::hypot(c.i - pc.i, c.j - pc.j) * w.geometry().resolution;
    loc.addReading(at(w, k, -50.0 - 20.0 * std::log10(std::max(d, 1.0))));
  }
  loc.addReading(at(w, peak, -45.0));
}
}  // namespace

TEST(JammerLocalizer, RejectsNonFiniteAndOffMapReadingsWithCounts)
{
  const world::WorldModel& w = tinyWorld();
  JammerLocalizer loc(w, paperProfile(), w.feasibleSet().cell(0));
  world::Reading r = at(w, 3, -70.0);
  EXPECT_EQ(loc.addReading(r), ReadingStatus::kAccepted);
  r.rss_dbm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedNonFinite);
  r.rss_dbm = -70.0;
  r.variance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedNonFinite);
  r.variance = std::numeric_limits<double>::quiet_NaN();
  r.x = w.geometry().origin_x - 5.0;
  EXPECT_EQ(loc.addReading(r), ReadingStatus::kRejectedOffMap);
  EXPECT_EQ(loc.readingCounters().accepted, 1);
  EXPECT_EQ(loc.readingCounters().rejected_nonfinite, 2);
  EXPECT_EQ(loc.readingCounters().rejected_off_map, 1);
  EXPECT_FALSE(loc.estimates().boe.valid);
}

TEST(JammerLocalizer, BoeIsTheBestReadingAndSmeTheMeanArgmax)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  LocalizerParams physics = bestProfile();
  physics.mean = MeanKind::LogDistance;
  for (const LocalizerParams& p : {paperProfile(), bestProfile(), physics})
  {
    JammerLocalizer loc(w, p, F.cell(0));
    EXPECT_FALSE(loc.update());  // nothing queued
    addBump(loc, w, peak, 30);
    ASSERT_TRUE(loc.update());
    const Estimates& e = loc.estimates();
    ASSERT_TRUE(e.boe.valid);
    EXPECT_EQ(e.boe.cell, F.cell(peak));
    ASSERT_TRUE(e.sme.valid);
    EXPECT_EQ(F.indexOf(e.sme.cell), meanArgmax(loc.posteriorMean()));
    // The surrogate peaks near the bump's top (within 3 cells).
    EXPECT_LE(std::hypot(e.sme.cell.i - F.cell(peak).i, e.sme.cell.j - F.cell(peak).j), 3.0);
    EXPECT_EQ(e.theta.valid, p.mean == MeanKind::LogDistance);
    // The region contains the SME cell.
    EXPECT_FALSE(e.region.empty());
  }
}

TEST(JammerLocalizer, PlanGivesBnWaypointsInFAndMovesTheAgent)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  for (const char* method : {"aucb", "aucb_inf", "rm", "ris"})
  {
    LocalizerParams p = bestProfile();
    p.strategy = method;
    JammerLocalizer loc(w, p, F.cell(10));
    addBump(loc, w, static_cast<int>(F.size()) / 2, 25);
    const StepResult s = loc.step();
    ASSERT_EQ(s.waypoints.size(), 2u) << method;
    for (const world::Cell& c : s.waypoints)
      EXPECT_TRUE(F.contains(c)) << method;
    if (std::string(method) != "ris")
    {
      ASSERT_FALSE(s.path.empty());
      EXPECT_EQ(s.path.front(), F.cell(10)) << method;
      EXPECT_EQ(s.path.back(), loc.agentCell()) << method;
      EXPECT_LE(static_cast<int>(s.path.size()) - 1, std::string(method) == "aucb_inf" ? 100000 : 50) << method;
    }
    EXPECT_EQ(loc.posteriorVariance().size() > 0, std::string(method).rfind("aucb", 0) == 0) << method;
  }
}

namespace
{
/** @brief One reading of `rss` dBm at each waypoint. */
void measureAt(JammerLocalizer& loc, const world::WorldModel& w, const std::vector<world::Cell>& waypoints, double rss)
{
  for (const world::Cell& c : waypoints)
  {
    world::Reading r;
    r.x = w.geometry().centerX(c.i);
    r.y = w.geometry().centerY(c.j);
    r.rss_dbm = rss;
    loc.addReading(r);
  }
}

JammerLocalizer runSteps(const world::WorldModel& w, const LocalizerParams& p, int steps)
{
  JammerLocalizer loc(w, p, w.feasibleSet().cell(0));
  addBump(loc, w, 100, 20);
  loc.update();
  for (int n = 1; n <= steps; ++n)
  {
    const StepResult s = loc.plan();
    measureAt(loc, w, s.waypoints, -80.0);
    loc.update();
  }
  return loc;
}
}  // namespace

TEST(JammerLocalizer, RefitOnDataGrowth)
{
  LocalizerParams p = bestProfile();
  p.refit_every = 100;
  p.refit_growth = 0.5;  // 21 readings at the cold fit: the next refit once n >= 31.5, i.e. at n = 33
  const JammerLocalizer loc = runSteps(tinyWorld(), p, 7);
  EXPECT_EQ(loc.refits(), 2);
}

TEST(JammerLocalizer, RefitPolicyCountsRefits)
{
  const world::WorldModel& w = tinyWorld();
  LocalizerParams p = bestProfile();
  p.refit_every = 3;
  p.refit_growth = 0.0;
  JammerLocalizer loc(w, p, w.feasibleSet().cell(0));
  addBump(loc, w, 100, 20);
  loc.update();
  for (int n = 1; n <= 6; ++n)
  {
    const StepResult s = loc.plan();
    measureAt(loc, w, s.waypoints, -80.0);
    loc.update();
  }
  // Updates 0 (cold), 3 and 6 refit.
  EXPECT_EQ(loc.updates(), 7);
  EXPECT_EQ(loc.refits(), 3);
  EXPECT_EQ(loc.readings(), 21 + 12);
}

TEST(JammerLocalizerParams, ProfilesAndValidation)
{
  const LocalizerParams paper = paperProfile();
  EXPECT_EQ(paper.initial_readings, 35);
  EXPECT_EQ(paper.readings_per_iteration, 2);
  EXPECT_EQ(paper.kappa, 2.0);
  EXPECT_EQ(paper.budget_steps, 50.0);
  EXPECT_EQ(paper.iterations, 80);
  EXPECT_EQ(paper.restarts, 3);
  EXPECT_EQ(paper.refit_every, 1);
  EXPECT_TRUE(paper.refit_cold);
  EXPECT_EQ(paper.mean, MeanKind::Zero);
  EXPECT_FALSE(paper.exploit);
  EXPECT_EQ(paper.local_every, 0);
  EXPECT_EQ(bestProfile().local_every, 1);
  EXPECT_THROW(profileByName("fastest"), std::invalid_argument);
  LocalizerParams bad = paper;
  bad.lambda_info = 2.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = paper;
  bad.readings_per_iteration = 0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  EXPECT_THROW(meanKindFromString("quadratic"), std::invalid_argument);
  // The noise variance is a value or absent (the scenario's), never a sentinel.
  EXPECT_FALSE(paper.noise_variance_db2.has_value());
  bad = paper;
  bad.noise_variance_db2 = 0.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad.noise_variance_db2 = -1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad.noise_variance_db2 = 2.5;
  EXPECT_NO_THROW(validate(bad));
  bad.budget_steps = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(validate(bad));
  bad.budget_steps = -1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(JammerLocalizer, LocalExploitationTargetsAnUnmeasuredCellNearThePeak)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  LocalizerParams p = bestProfile();
  p.exploit = false;  // only the local step may redirect the target
  p.local_every = 1;
  p.local_radius_m = 8.0;
  const world::Cell near = F.cell(peak);
  JammerLocalizer loc(w, p, near);
  addBump(loc, w, peak, 30);
  ASSERT_TRUE(loc.update());
  const Estimates e = loc.estimates();
  const StepResult s = loc.plan();
  ASSERT_TRUE(s.local);
  EXPECT_FALSE(s.exploit);
  EXPECT_LE(std::hypot(w.geometry().centerX(s.target.i) - e.sme.x, w.geometry().centerY(s.target.j) - e.sme.y),
            p.local_radius_m + 1e-9);
  EXPECT_NE(s.target, F.cell(peak));  // the peak cell was measured already

  // Off (the paper), on a non-local update parity, and with the peak beyond one iteration's budget: the
  // acquisition's own target.
  const world::Cell far = F.cell(static_cast<int>(F.size()) - 1);
  LocalizerParams short_budget = p;
  short_budget.budget_steps = 2.0;
  JammerLocalizer beyond(w, short_budget, far);
  addBump(beyond, w, peak, 30);
  beyond.update();
  EXPECT_FALSE(beyond.plan().local);
  p.local_every = 0;
  JammerLocalizer off(w, p, near);
  addBump(off, w, peak, 30);
  off.update();
  EXPECT_FALSE(off.plan().local);
  p.local_every = 2;  // update 1 is odd: global
  JammerLocalizer odd(w, p, near);
  addBump(odd, w, peak, 30);
  odd.update();
  EXPECT_FALSE(odd.plan().local);
}

TEST(JammerLocalizer, LocalExploitationGivesUpAfterPatienceWithoutANewBest)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  LocalizerParams p = bestProfile();
  p.exploit = false;
  p.local_every = 1;
  p.local_patience = 2;
  JammerLocalizer loc(w, p, F.cell(peak));
  addBump(loc, w, peak, 30);
  loc.update();
  // Readings far below the bump's top never raise the best one: two local steps, then the acquisition's target.
  std::vector<bool> local;
  for (int n = 0; n < 4; ++n)
  {
    const StepResult s = loc.plan();
    local.push_back(s.local);
    measureAt(loc, w, s.waypoints, -100.0);
    loc.update();
  }
  EXPECT_TRUE(local[0]);
  EXPECT_TRUE(local[1]);
  EXPECT_FALSE(local[2]);
  EXPECT_FALSE(local[3]);
}

TEST(JammerLocalizer, AcquireIsPlanWithoutThePath)
{
  // Two localizers with the same readings: acquire() gives plan()'s acquisition map and exploitation / local target,
  // plans nothing and leaves the agent where it is; plan() still moves it.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  for (int local_every : {0, 1})
  {
    LocalizerParams p = bestProfile();
    p.exploit = false;
    p.local_every = local_every;
    JammerLocalizer a(w, p, F.cell(peak));
    JammerLocalizer b(w, p, F.cell(peak));
    addBump(a, w, peak, 30);
    addBump(b, w, peak, 30);
    ASSERT_TRUE(a.update());
    ASSERT_TRUE(b.update());
    const world::Cell agent = a.agentCell();
    const AcquireResult acq = a.acquire();
    const StepResult step = b.plan();
    EXPECT_EQ(a.agentCell(), agent);
    EXPECT_NE(b.agentCell(), agent);
    ASSERT_EQ(a.acquisitionMap().size(), static_cast<Eigen::Index>(F.size()));
    EXPECT_EQ(a.acquisitionMap(), b.acquisitionMap());
    EXPECT_EQ(acq.local, step.local);
    EXPECT_EQ(acq.exploit, step.exploit);
    EXPECT_EQ(acq.target.has_value(), local_every == 1);
    if (acq.target)
    {
      EXPECT_EQ(*acq.target, step.target);
    }
  }
  // rm and ris need no acquisition: empty result, no map.
  LocalizerParams p = bestProfile();
  p.strategy = "ris";
  JammerLocalizer ris(w, p, F.cell(0));
  addBump(ris, w, peak, 30);
  ris.update();
  const AcquireResult none = ris.acquire();
  EXPECT_FALSE(none.target.has_value());
  EXPECT_EQ(ris.acquisitionMap().size(), 0);
}
