// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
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
    // The jammer list: the first estimate is the one above.
    ASSERT_GE(e.jammers.size(), 1u);
    EXPECT_LE(e.jammers.size(), static_cast<std::size_t>(p.max_jammers));
    EXPECT_EQ(e.jammers[0].boe.cell, e.boe.cell);
    EXPECT_EQ(e.jammers[0].sme.cell, e.sme.cell);
    EXPECT_EQ(e.jammers[0].region_radius_m, e.region_radius_m);
    EXPECT_DOUBLE_EQ(e.jammers[0].peak_dbm, -45.0);
    EXPECT_GE(e.jammers[0].confidence, 0.0);
    EXPECT_LE(e.jammers[0].confidence, 1.0);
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

namespace
{
/** @brief A jammer at F index `peak` measured out: a reading at every F cell within radius_m of it, -45 dBm at the
 *         peak falling 20 dB per decade of distance; the rest of F unmeasured. */
void measureOutPeak(JammerLocalizer& loc, const world::WorldModel& w, int peak, double radius_m, int skip = -1)
{
  const world::FeasibleSet& F = w.feasibleSet();
  const world::GridGeometry& g = w.geometry();
  const world::Cell pc = F.cell(peak);
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const world::Cell c = F.cell(k);
    const double d = std::hypot(c.i - pc.i, c.j - pc.j) * g.resolution;
    if (d <= radius_m && static_cast<int>(k) != skip)
      loc.addReading(at(w, static_cast<int>(k), -45.0 - 20.0 * std::log10(std::max(d, 1.0))));
  }
}

/** @brief The search tests' set-up: the best profile with the search on. */
LocalizerParams searchParams()
{
  LocalizerParams p = bestProfile();
  p.search_jammers = true;
  p.lobe_margin_db = 10.0;  // the unmeasured far cells stay unexplained on this small map
  // On this small map the prior mean of the unread cells is near the tests, so they would all count as a bump;
  // the preference has its own test (SearchGoesFirstToABumpTheReadingsShow).
  p.search_evidence_db = -1000.0;
  p.search_scan_gain = 0.0;  // likewise the scan (SearchGoesToAJammerOnlyItsShoulderShows)
  return p;
}

/** @brief The search tests' jammer: an F index a third of the way into F, away from the map's edges. */
int searchPeak(const world::FeasibleSet& F) { return static_cast<int>(F.size()) / 3; }
}  // namespace

TEST(JammerLocalizer, SearchLeavesAMeasuredOutPeakForWhereAJammerCanStillBe)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const world::GridGeometry& g = w.geometry();
  const int peak = searchPeak(F);
  const world::Cell pc = F.cell(peak);
  const LocalizerParams p = searchParams();
  auto measuredOut = [&](const LocalizerParams& params) {
    auto loc = std::make_unique<JammerLocalizer>(w, params, pc);
    measureOutPeak(*loc, w, peak, params.local_radius_m + 4.0);
    EXPECT_TRUE(loc->update());
    return loc;
  };

  auto on = measuredOut(p);
  ASSERT_FALSE(on->estimates().jammers.empty());
  EXPECT_EQ(on->estimates().jammers.front().boe.cell, pc);
  const AcquireResult a = on->acquire();
  EXPECT_TRUE(a.search);
  EXPECT_FALSE(a.exploit);
  EXPECT_FALSE(a.local);
  EXPECT_FALSE(a.target.has_value());  // the strategy plans to the map's maximum
  // The map is the unexplained UCB: negative at the measured-out peak, positive at its maximum, away from the peak.
  const Eigen::VectorXd& m = on->acquisitionMap();
  ASSERT_EQ(m.size(), static_cast<Eigen::Index>(F.size()));
  Eigen::Index top = 0;
  m.maxCoeff(&top);
  EXPECT_LT(m[peak], 0.0);
  EXPECT_GT(m[top], 0.0);
  const world::Cell tc = F.cell(static_cast<std::size_t>(top));
  EXPECT_GT(std::hypot(tc.i - pc.i, tc.j - pc.j) * g.resolution, p.local_radius_m);
  const StepResult s = on->plan();
  EXPECT_TRUE(s.search);

  // Off: the usual steps (the acquisition's map, no search).
  LocalizerParams off = p;
  off.search_jammers = false;
  EXPECT_FALSE(measuredOut(off)->acquire().search);
  // A lobe test that explains every cell: nothing left to search for.
  LocalizerParams explained = p;
  explained.lobe_margin_db = 1000.0;
  EXPECT_FALSE(measuredOut(explained)->acquire().search);
  // A peak not measured out yet (its surroundings unmeasured): the usual steps first.
  auto fresh = std::make_unique<JammerLocalizer>(w, p, pc);
  measureOutPeak(*fresh, w, peak, 0.0);
  addBump(*fresh, w, peak, 30);
  ASSERT_TRUE(fresh->update());
  EXPECT_FALSE(fresh->acquire().search);
}

TEST(JammerLocalizer, SearchReadsTheUnreadNeighboursOfAMeasuredOutPeakFirst)
{
  // The model smooths the field's sharp peak, so an unread neighbour of the best reading can hold the jammer with
  // a UCB below that reading: the search reads it before it leaves the peak.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = searchPeak(F);
  const world::Cell pc = F.cell(peak);
  const LocalizerParams p = searchParams();
  int gap = -1;  // a diagonal neighbour of the peak, left unread
  for (int di : {-1, 1})
    for (int dj : {-1, 1})
      if (gap < 0)
        gap = F.indexOf(world::Cell{pc.i + di, pc.j + dj});
  ASSERT_GE(gap, 0);
  JammerLocalizer loc(w, p, pc);
  measureOutPeak(loc, w, peak, p.local_radius_m + 4.0, gap);
  ASSERT_TRUE(loc.update());
  ASSERT_FALSE(loc.estimates().jammers.empty());
  ASSERT_EQ(loc.estimates().jammers.front().boe.cell, pc);
  const AcquireResult a = loc.acquire();
  EXPECT_TRUE(a.search);
  ASSERT_TRUE(a.target.has_value());
  EXPECT_EQ(*a.target, F.cell(static_cast<std::size_t>(gap)));
  // Once it is read, the search goes on to the unexplained UCB as before.
  loc.addReading(at(w, gap, -45.0 - 20.0 * std::log10(std::hypot(1.0, 1.0) * w.geometry().resolution)));
  ASSERT_TRUE(loc.update());
  const AcquireResult b = loc.acquire();
  EXPECT_TRUE(b.search);
  EXPECT_FALSE(b.target.has_value());
}

TEST(JammerLocalizer, SearchKeepsItsTargetUntilItIsRead)
{
  // With a budget per iteration the unexplained UCB's maximum moves as readings arrive; the search keeps heading
  // for the target it planned to while that target is unread and may still hold a jammer.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = searchPeak(F);
  const LocalizerParams p = searchParams();
  JammerLocalizer loc(w, p, F.cell(peak));
  measureOutPeak(loc, w, peak, p.local_radius_m + 4.0);
  ASSERT_TRUE(loc.update());
  const AcquireResult a = loc.acquire();
  ASSERT_TRUE(a.search);
  ASSERT_FALSE(a.target.has_value());  // the first search plan: the strategy's own target, the map's maximum
  const int top = meanArgmax(loc.acquisitionMap());
  ASSERT_GE(top, 0);
  // Readings that do not reach it (the path's first cells, here at the peak): the same target, now explicit.
  loc.addReading(at(w, peak, -45.0));
  ASSERT_TRUE(loc.update());
  const AcquireResult b = loc.acquire();
  EXPECT_TRUE(b.search);
  ASSERT_TRUE(b.target.has_value());
  EXPECT_EQ(*b.target, F.cell(static_cast<std::size_t>(top)));
  // Read (at the floor): the search plans on the map again.
  loc.addReading(at(w, top, -110.0));
  ASSERT_TRUE(loc.update());
  const AcquireResult c = loc.acquire();
  EXPECT_TRUE(c.search);
  EXPECT_FALSE(c.target.has_value());
}

namespace
{
/** @brief Readings around a cell, none at it, a little below the lobe test of a measured-out jammer (as near a second
 *         jammer whose sharp peak no reading has hit yet), and floor readings around the jammer's disc elsewhere. */
class BumpScene
{
public:
  BumpScene() : w_(tinyWorld()), F_(w_.feasibleSet()), pc_(F_.cell(searchPeak(F_)))
  {
    // The bump's cell: ~28 m from the peak, its 8 neighbours in F.
    for (std::size_t k = 0; k < F_.size() && bump_ < 0; ++k)
    {
      const world::Cell c = F_.cell(k);
      if (std::abs(distance(c, pc_) - 28.0) > 1.0)
        continue;
      bool inner = true;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          inner = inner && F_.indexOf(world::Cell{c.i + di, c.j + dj}) >= 0;
      if (inner)
        bump_ = static_cast<int>(k);
    }
  }

  int bump() const { return bump_; }
  const world::FeasibleSet& F() const { return F_; }
  /** @brief Whether set-up read F index k. */
  bool read(std::size_t k) const { return read_[k]; }

  /** @brief The floor and lobe tests of the measured-out jammer (its best reading peak_dbm at the peak). */
  double tests(const LocalizerParams& p, const world::Cell& c, double peak_dbm = -45.0) const
  {
    const double r0 = p.lobe_ref_distance_m;
    return std::max(-110.0 + p.peak_floor_margin_db,
                    peak_dbm - 20.0 * std::log10(std::max(distance(c, pc_), r0) / r0) + p.lobe_margin_db);
  }

  std::unique_ptr<JammerLocalizer> setUp(const LocalizerParams& p)
  {
    const world::Cell bc = F_.cell(static_cast<std::size_t>(bump_));
    read_.assign(F_.size(), false);
    auto loc = std::make_unique<JammerLocalizer>(w_, p, pc_);
    measureOutPeak(*loc, w_, searchPeak(F_), p.local_radius_m + 4.0);
    for (std::size_t k = 0; k < F_.size(); ++k)
      read_[k] = distance(F_.cell(k), pc_) <= p.local_radius_m + 4.0;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (di != 0 || dj != 0)
        {
          const int k = F_.indexOf(world::Cell{bc.i + di, bc.j + dj});
          loc->addReading(at(w_, k, tests(p, bc) - 2.0));
          read_[static_cast<std::size_t>(k)] = true;
        }
    // Floor readings on every other cell around the peak's disc, away from the bump: the prior mean of the unread
    // cells drops below the tests, as on a city map, where most readings are near the floor.
    for (std::size_t k = 0; k < F_.size(); ++k)
    {
      const world::Cell c = F_.cell(k);
      const double d = distance(c, pc_);
      if ((c.i + c.j) % 2 == 0 && d > p.local_radius_m + 4.0 && d < 50.0 && distance(c, bc) > 2.0 * p.local_radius_m)
      {
        loc->addReading(at(w_, static_cast<int>(k), -110.0));
        read_[k] = true;
      }
    }
    EXPECT_TRUE(loc->update());
    return loc;
  }

  /** @brief The unread cell of largest unexplained UCB among those whose mean comes near the tests, -1 none. */
  int bumpTarget(const JammerLocalizer& loc, const LocalizerParams& p) const
  {
    const Eigen::VectorXd& mean = loc.posteriorMean();
    const Eigen::VectorXd& u = loc.acquisitionMap();
    const double peak_dbm = loc.estimates().jammers.front().peak_dbm;
    int best = -1;
    for (std::size_t k = 0; k < F_.size(); ++k)
      if (!read_[k] && u[k] > 0.0 && mean[k] >= tests(p, F_.cell(k), peak_dbm) - p.search_evidence_db &&
          (best < 0 || u[k] > u[best]))
        best = static_cast<int>(k);
    return best;
  }

private:
  double distance(const world::Cell& a, const world::Cell& b) const
  {
    return std::hypot(a.i - b.i, a.j - b.j) * w_.geometry().resolution;
  }

  const world::WorldModel& w_;
  const world::FeasibleSet& F_;
  const world::Cell pc_;
  int bump_ = -1;
  std::vector<bool> read_;
};

LocalizerParams bumpParams()
{
  LocalizerParams p = searchParams();
  p.search_evidence_db = LocalizerParams().search_evidence_db;
  return p;
}
}  // namespace

TEST(JammerLocalizer, SearchGoesFirstToABumpTheReadingsShow)
{
  // The search names its target among the unread cells whose mean itself comes within search_evidence_db of the
  // tests, not the map's maximum.
  BumpScene scene;
  ASSERT_GE(scene.bump(), 0);
  LocalizerParams p = bumpParams();
  auto with = scene.setUp(p);
  ASSERT_EQ(with->estimates().jammers.size(), 1u);  // the bump's readings are below the lobe test
  const AcquireResult a = with->acquire();
  EXPECT_TRUE(a.search);
  ASSERT_TRUE(a.target.has_value());
  const int expected = scene.bumpTarget(*with, p);
  ASSERT_GE(expected, 0);
  EXPECT_EQ(*a.target, scene.F().cell(static_cast<std::size_t>(expected)));
  // The map's maximum is elsewhere, on a cell whose optimism is its variance (its mean far below the tests).
  const Eigen::VectorXd& u = with->acquisitionMap();
  const int top = meanArgmax(u);
  ASSERT_GE(top, 0);
  EXPECT_NE(top, expected);
  const world::Cell tc = scene.F().cell(static_cast<std::size_t>(top));
  EXPECT_LT(with->posteriorMean()[top], scene.tests(p, tc) - p.search_evidence_db);
  // Without the preference the strategy plans to that maximum.
  p.search_evidence_db = -1000.0;
  const AcquireResult b = scene.setUp(p)->acquire();
  EXPECT_TRUE(b.search);
  EXPECT_FALSE(b.target.has_value());
}

TEST(JammerLocalizer, SearchGivesABumpUpAfterPatienceWithoutANewBestOrEstimate)
{
  // K plans on the bump that bring neither a new best reading nor a new estimate: the next plans go to the map's
  // maximum; a new best reading re-arms the preference. Patience 0 never gives up.
  BumpScene scene;
  ASSERT_GE(scene.bump(), 0);
  for (int patience : {0, 3})
  {
    SCOPED_TRACE(patience);
    LocalizerParams p = bumpParams();
    p.search_evidence_patience = patience;
    auto loc = scene.setUp(p);
    int target = -1;
    for (int plan = 0; plan < 5; ++plan)
    {
      SCOPED_TRACE(plan);
      const AcquireResult a = loc->acquire();  // the agent stays: no reading, no new best
      EXPECT_TRUE(a.search);
      if (plan == 0)
        target = scene.bumpTarget(*loc, p);
      ASSERT_GE(target, 0);
      if (patience == 0 || plan < patience)
      {
        ASSERT_TRUE(a.target.has_value());
        EXPECT_EQ(*a.target, scene.F().cell(static_cast<std::size_t>(target)));
      }
      else if (a.target)  // the map's maximum, kept
      {
        EXPECT_EQ(*a.target, scene.F().cell(static_cast<std::size_t>(meanArgmax(loc->acquisitionMap()))));
      }
    }
    // A new best reading at the jammer's peak: back to a bump (patience 0 keeps the one it has).
    loc->addReading(at(tinyWorld(), searchPeak(scene.F()), -44.0));
    ASSERT_TRUE(loc->update());
    ASSERT_EQ(loc->estimates().jammers.size(), 1u);
    const AcquireResult again = loc->acquire();
    EXPECT_TRUE(again.search);
    ASSERT_TRUE(again.target.has_value());
    const int expected = patience == 0 ? target : scene.bumpTarget(*loc, p);
    ASSERT_GE(expected, 0);
    EXPECT_EQ(*again.target, scene.F().cell(static_cast<std::size_t>(expected)));
  }
}

TEST(JammerLocalizer, SearchGoesToAJammerOnlyItsShoulderShows)
{
  // A measured-out jammer and the shoulder of an equal one 30 m away (readings 8-20 m from it, below the lobe test,
  // none nearer): with search_scan_gain the search plans to the second one's cell, without it elsewhere; the scan
  // counts against the bump patience.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const double res = w.geometry().resolution;
  const int peak = searchPeak(F);
  const world::Cell pc = F.cell(peak);
  auto metres = [&](const world::Cell& a, const world::Cell& b) { return std::hypot(a.i - b.i, a.j - b.j) * res; };
  int hidden = -1;
  for (std::size_t k = 0; k < F.size() && hidden < 0; ++k)
    if (std::abs(metres(F.cell(k), pc) - 30.0) <= 1.0 && metres(F.cell(k), pc) > 0.0)
      hidden = static_cast<int>(k);
  ASSERT_GE(hidden, 0);
  const world::Cell hc = F.cell(static_cast<std::size_t>(hidden));
  auto scene = [&](const LocalizerParams& p) {
    auto loc = std::make_unique<JammerLocalizer>(w, p, pc);
    measureOutPeak(*loc, w, peak, p.local_radius_m + 4.0);
    for (std::size_t k = 0; k < F.size(); ++k)
    {
      const double dh = metres(F.cell(k), hc);
      if (dh >= 8.0 && dh <= 20.0 && metres(F.cell(k), pc) > p.local_radius_m + 4.0)
        loc->addReading(at(w, static_cast<int>(k), -45.0 - 20.0 * std::log10(dh)));
    }
    EXPECT_TRUE(loc->update());
    EXPECT_EQ(loc->estimates().jammers.size(), 1u);  // the shoulder stays below the lobe test
    return loc;
  };
  LocalizerParams p = searchParams();
  p.search_scan_gain = 1.0;
  p.search_evidence_patience = 3;
  auto with = scene(p);
  for (int plan = 0; plan < 4; ++plan)
  {
    SCOPED_TRACE(plan);
    const AcquireResult a = with->acquire();  // the agent stays: no new best reading
    EXPECT_TRUE(a.search);
    if (plan < 3)
    {
      ASSERT_TRUE(a.target.has_value());
      EXPECT_LE(metres(*a.target, hc), 6.0);
    }
    else if (a.target)
    {
      EXPECT_GT(metres(*a.target, hc), 6.0);  // patience spent: the map's maximum
    }
  }
  for (double gain : {0.0, 1e9})
  {
    SCOPED_TRACE(gain);
    p.search_scan_gain = gain;
    const AcquireResult b = scene(p)->acquire();
    EXPECT_TRUE(b.search);
    if (b.target)
    {
      EXPECT_GT(metres(*b.target, hc), 6.0);
    }
  }
}

TEST(JammerLocalizer, SearchHasNothingToDoWithoutAJammer)
{
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  LocalizerParams p = bestProfile();
  p.search_jammers = true;
  JammerLocalizer loc(w, p, F.cell(0));
  for (int k = 0; k < static_cast<int>(F.size()); k += 40)
    loc.addReading(at(w, k, -110.0));  // every reading at the floor: no estimate
  ASSERT_TRUE(loc.update());
  EXPECT_TRUE(loc.estimates().jammers.empty());
  EXPECT_FALSE(loc.acquire().search);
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

TEST(JammerLocalizer, CoordinatedRobotsPlanAroundCommittedOnesAndNeverShareATarget)
{
  // Three robots at one cell with one model: alone, each plans to the same acquisition maximum; committing each plan
  // (target + reading cells) before the next robot plans spreads them, and lowers the variance they plan on there.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  LocalizerParams p = bestProfile();
  p.exploit = false;
  p.local_every = 0;
  for (bool coordinated : {false, true})
  {
    JammerLocalizer loc(w, p, F.cell(0));
    EXPECT_EQ(loc.addRobot(F.cell(0)), 1);
    EXPECT_EQ(loc.addRobot(F.cell(0)), 2);
    EXPECT_EQ(loc.robots(), 3);
    addBump(loc, w, peak, 30);
    ASSERT_TRUE(loc.update());
    const Eigen::VectorXd variance = loc.posteriorVariance();
    std::vector<world::Cell> targets;
    std::vector<Eigen::VectorXd> maps;
    std::vector<world::Cell> first_waypoints;
    for (int r = 0; r < 3; ++r)
    {
      const StepResult s = loc.plan(r);
      maps.push_back(loc.acquisitionMap());
      if (r == 0)
        first_waypoints = s.waypoints;
      ASSERT_EQ(s.status, planning::PlanStatus::kOk) << s.message;
      EXPECT_EQ(loc.agentCell(r), s.path.back());
      targets.push_back(s.target);
      if (coordinated)
      {
        loc.commit(s.target, s.waypoints);
        EXPECT_EQ(loc.committedTargets().size(), static_cast<std::size_t>(r + 1));
      }
    }
    if (!coordinated)
    {
      EXPECT_EQ(targets[0], targets[1]);
      EXPECT_EQ(targets[1], targets[2]);
      continue;
    }
    EXPECT_NE(targets[0], targets[1]);
    EXPECT_NE(targets[0], targets[2]);
    EXPECT_NE(targets[1], targets[2]);
    for (const world::Cell& c : first_waypoints)  // robot 1 plans on less uncertainty where robot 0 will read
      EXPECT_LT(maps[1][F.indexOf(c)], maps[0][F.indexOf(c)]);
    // The model itself is unchanged by commitments; update() forgets them.
    EXPECT_EQ(loc.posteriorVariance(), variance);
    loc.addReading(at(w, peak, -46.0));
    ASSERT_TRUE(loc.update());
    EXPECT_TRUE(loc.committedTargets().empty());
  }
  JammerLocalizer one(w, p, F.cell(0));
  EXPECT_THROW(one.plan(1), std::out_of_range);
  EXPECT_THROW(one.agentCell(-1), std::out_of_range);
}

namespace
{
/** @brief Every map and estimate the localizer publishes is finite (issue 15: numerical robustness). */
void expectFiniteOutputs(const JammerLocalizer& loc, const std::string& what)
{
  ASSERT_GT(loc.posteriorMean().size(), 0) << what;
  EXPECT_TRUE(loc.posteriorMean().allFinite()) << what;
  if (loc.posteriorVariance().size() > 0)
  {
    EXPECT_TRUE(loc.posteriorVariance().allFinite()) << what;
    EXPECT_GE(loc.posteriorVariance().minCoeff(), 0.0) << what;
    EXPECT_TRUE(std::isfinite(loc.estimates().region_radius_m)) << what;
    EXPECT_TRUE(std::isfinite(loc.estimates().max_sigma_region_db)) << what;
  }
  if (loc.acquisitionMap().size() > 0)
  {
    EXPECT_TRUE(loc.acquisitionMap().allFinite()) << what;
  }
  const Estimates& e = loc.estimates();
  for (const Estimate* s : {&e.boe, &e.sme})
  {
    EXPECT_TRUE(s->valid) << what;
    EXPECT_TRUE(std::isfinite(s->x) && std::isfinite(s->y)) << what;
  }
  EXPECT_TRUE(std::isfinite(loc.model().logMarginalLikelihood())) << what;
}

/** @brief Feed `values` at `cells` (F indices) in batches of `batch`, plan after every update; check the outputs. */
void stream(JammerLocalizer& loc, const world::WorldModel& w, const std::vector<int>& cells,
            const std::vector<double>& values, int batch, const std::string& what)
{
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    ASSERT_EQ(loc.addReading(at(w, cells[i], values[i])), ReadingStatus::kAccepted) << what;
    if ((i + 1) % static_cast<std::size_t>(batch) == 0 || i + 1 == cells.size())
    {
      loc.update();
      loc.plan();
      expectFiniteOutputs(loc, what + " after " + std::to_string(i + 1) + " readings");
      if (::testing::Test::HasFailure())
        return;
    }
  }
}

/** @brief A smooth field over F with its peak at F index `peak` (dBm, floor -110). */
double bump(const world::WorldModel& w, int peak, int k)
{
  const world::Cell a = w.feasibleSet().cell(peak), c = w.feasibleSet().cell(k);
  const double d = std::hypot(a.i - c.i, a.j - c.j) * w.geometry().resolution;
  return std::max(-50.0 - 20.0 * std::log10(std::max(d, 1.0)), -110.0);
}
}  // namespace

TEST(JammerLocalizerRobustness, IdenticalPositionsAndLongConstantRuns)
{
  const world::WorldModel& w = tinyWorld();
  const int nF = static_cast<int>(w.feasibleSet().size());
  JammerLocalizer loc(w, bestProfile(), w.feasibleSet().cell(0));
  std::vector<int> cells;
  std::vector<double> values;
  for (int i = 0; i < 35; ++i)
  {
    cells.push_back((i * 61) % nF);
    values.push_back(bump(w, 100, cells.back()));
  }
  stream(loc, w, cells, values, 35, "D0");
  // 3000 readings at one cell (alternating by 1 dB), then 3000 identical readings at another one.
  cells.assign(3000, 7);
  values.assign(3000, -70.0);
  for (std::size_t i = 0; i < values.size(); i += 2)
    values[i] = -71.0;
  stream(loc, w, cells, values, 250, "one cell");
  cells.assign(3000, 300);
  values.assign(3000, -88.0);
  stream(loc, w, cells, values, 500, "constant run");
  const gp::SurrogateStats st = loc.modelStats();
  EXPECT_EQ(st.readings, 6035);
  EXPECT_EQ(loc.readings(), 6035);
  EXPECT_EQ(loc.readingCounters().accepted, 6035);
  EXPECT_EQ(st.regime, gp::Regime::kMerged);
  EXPECT_LE(st.cells, 37);
  EXPECT_LE(st.rows, 2 * st.cells);
  EXPECT_EQ(loc.fitFailures(), 0);
}

TEST(JammerLocalizerRobustness, SpikesAndImplausibleValues)
{
  const world::WorldModel& w = tinyWorld();
  const int nF = static_cast<int>(w.feasibleSet().size()), peak = nF / 2;
  std::vector<int> cells;
  std::vector<double> values;
  for (int i = 0; i < 600; ++i)
  {
    const int k = (i * 37 + 11) % nF;
    cells.push_back(k);
    // After D0 (the first batch of 40), every 13th reading a +60 dB spike, every 17th -200 dBm.
    values.push_back(bump(w, peak, k) + (i >= 40 && i % 13 == 12 ? 60.0 : 0.0));
    if (i >= 40 && i % 17 == 16)
      values.back() = -200.0;
  }
  cells.push_back(peak);
  values.push_back(bump(w, peak, peak));
  for (const double gate : {0.0, 4.0})
  {
    LocalizerParams p = bestProfile();
    p.outlier_gate = gate;
    JammerLocalizer loc(w, p, w.feasibleSet().cell(0));
    stream(loc, w, cells, values, 40, "gate " + std::to_string(gate));
    EXPECT_EQ(loc.readings(), 601);
    const world::Cell boe = loc.estimates().boe.cell;
    if (gate == 0.0)
    {
      EXPECT_EQ(loc.readingCounters().gated, 0);
      EXPECT_NE(boe, w.feasibleSet().cell(peak));  // a spike is the best reading
    }
    else
    {
      // The 43 spikes and 33 lows are gated (a few true readings may be too): the best reading left is the peak's.
      EXPECT_GE(loc.readingCounters().gated, 43);
      EXPECT_LT(loc.readingCounters().gated, 110);
      EXPECT_EQ(boe, w.feasibleSet().cell(peak));
    }
  }
  // No receiver reports |value| > kMaxAbsDbm: rejected and counted, not modelled.
  JammerLocalizer loc(w, bestProfile(), w.feasibleSet().cell(0));
  EXPECT_EQ(loc.addReading(at(w, 3, 1e300)), ReadingStatus::kRejectedNonFinite);
  EXPECT_EQ(loc.addReading(at(w, 3, -2000.0)), ReadingStatus::kRejectedNonFinite);
  EXPECT_EQ(loc.readingCounters().rejected_nonfinite, 2);
}

TEST(JammerLocalizerRobustness, AllReadingsAtTheFloor)
{
  const world::WorldModel& w = tinyWorld();
  const int nF = static_cast<int>(w.feasibleSet().size());
  for (const char* profile : {"best", "paper"})
  {
    JammerLocalizer loc(w, profileByName(profile), w.feasibleSet().cell(0));
    std::vector<int> cells;
    for (int i = 0; i < 400; ++i)
      cells.push_back((i * 53) % nF);
    stream(loc, w, cells, std::vector<double>(cells.size(), -110.0), 50, profile);
    EXPECT_TRUE(loc.model().dataStatus().constant_targets || loc.model().scaling().scale == 1.0) << profile;
    EXPECT_LT((loc.posteriorMean().array() + 110.0).abs().maxCoeff(), 1e-6) << profile;
    EXPECT_TRUE(loc.estimates().jammers.empty()) << profile;  // no jammer
    EXPECT_TRUE(loc.estimates().boe.valid) << profile;          // the paper's estimate is still reported
  }
}

TEST(JammerLocalizerRobustness, AReadingEveryTenthOfAMetre)
{
  // Along one row of cells, a reading every 0.1 m (20 per 2 m cell), three passes.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const world::GridGeometry& g = w.geometry();
  JammerLocalizer loc(w, bestProfile(), F.cell(0));
  const int peak = static_cast<int>(F.size()) / 2;
  const world::Cell pc = F.cell(peak);
  long sent = 0;
  for (int pass = 0; pass < 3; ++pass)
    for (double x = g.origin_x + 0.05; x < g.origin_x + g.nx * g.resolution; x += 0.1)
    {
      world::Reading r;
      r.x = x;
      r.y = g.centerY(pc.j) + 0.3 * pass;
      const world::Cell c = g.cellAt(r.x, r.y);
      r.rss_dbm = -60.0 - 0.2 * std::abs(c.i - pc.i) + 0.1 * pass;
      if (loc.addReading(r) != ReadingStatus::kAccepted)
        continue;
      ++sent;
      if (sent % 60 == 0)
      {
        loc.update();
        loc.plan();
        expectFiniteOutputs(loc, "0.1 m readings after " + std::to_string(sent));
        ASSERT_FALSE(::testing::Test::HasFailure());
      }
    }
  loc.update();
  EXPECT_EQ(loc.readings(), sent);
  EXPECT_GT(sent, 3 * 10 * g.nx - 10);
  const gp::SurrogateStats st = loc.modelStats();
  EXPECT_LE(st.cells, g.nx);  // one row of cells (readings off F in buildings included)
  EXPECT_LE(st.rows, 2 * st.cells);
  EXPECT_EQ(loc.estimates().boe.cell.j, pc.j);
}

TEST(JammerLocalizerRobustness, ThirtyThousandReadingsStayBounded)
{
  // A random walk over F with a reading per step, 30,000 readings in 120 updates: the model stays within its
  // bounds, every reading is counted, the outputs stay finite.
  const world::WorldModel& w = tinyWorld();
  const world::FeasibleSet& F = w.feasibleSet();
  const int peak = static_cast<int>(F.size()) / 3;
  LocalizerParams p = bestProfile();
  JammerLocalizer loc(w, p, F.cell(0));
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.6);
  std::uniform_int_distribution<int> dir(0, 3);
  world::Cell c = F.cell(0);
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  long max_rows = 0;
  for (int i = 1; i <= 30000; ++i)
  {
    const int d = dir(rng);
    const world::Cell next{c.i + di[d], c.j + dj[d]};
    if (F.contains(next))
      c = next;
    const int k = F.indexOf(c);
    ASSERT_EQ(loc.addReading(at(w, k, bump(w, peak, k) + noise(rng))), ReadingStatus::kAccepted);
    if (i % 250 == 0)
    {
      loc.update();
      max_rows = std::max(max_rows, loc.modelStats().rows);
      if (i % 5000 == 0)
      {
        loc.plan();
        expectFiniteOutputs(loc, "random walk after " + std::to_string(i));
      }
    }
  }
  const gp::SurrogateStats st = loc.modelStats();
  EXPECT_EQ(st.readings, 30000);
  EXPECT_EQ(loc.readingCounters().accepted, 30000);
  EXPECT_EQ(st.regime, gp::Regime::kMerged);
  EXPECT_LE(max_rows, 2L * p.inducing_max);
  EXPECT_LE(st.centres, p.inducing_max);
  EXPECT_LE(st.lml_rows, p.lml_max_cells);
  EXPECT_EQ(loc.fitFailures(), 0);
}
