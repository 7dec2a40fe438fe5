// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/team_acquisition.h"
#include "localization_fixtures.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;

namespace
{
/** A localizer with three robots at F index 0 and readings of a bump peaking at F index `peak`. */
JammerLocalizer teamOfThree(const world::WorldModel& w, int peak)
{
  const world::FeasibleSet& F = w.feasibleSet();
  LocalizerParams p = bestProfile();
  p.exploit = false;
  p.local_every = 0;
  JammerLocalizer loc(w, p, F.cell(0));
  loc.addRobot(F.cell(0));
  loc.addRobot(F.cell(0));
  const world::Cell pc = F.cell(peak);
  for (int k = 7; k < static_cast<int>(F.size()); k += static_cast<int>(F.size()) / 30)
  {
    const world::Cell c = F.cell(k);
    world::Reading r;
    r.x = w.geometry().centerX(c.i);
    r.y = w.geometry().centerY(c.j);
    r.rss_dbm = -50.0 - 20.0 * std::log10(std::max(std::hypot(c.i - pc.i, c.j - pc.j) * w.geometry().resolution, 1.0));
    loc.addReading(r);
  }
  loc.update();
  return loc;
}
}  // namespace

TEST(TeamAcquisition, CoordinatedTargetsDifferFromEachOtherAndFromTheGoalsBeingDriven)
{
  const world::WorldModel& w = ajl_localization_test::tinyWorld();
  const int peak = static_cast<int>(w.feasibleSet().size()) / 3;
  JammerLocalizer loc = teamOfThree(w, peak);
  const std::vector<std::vector<world::Cell>> unknown(3);

  const std::vector<TeamTarget> alone = acquireTeam(loc, unknown, false);
  ASSERT_EQ(alone.size(), 3u);
  EXPECT_EQ(alone[0].target, alone[1].target);  // same cell, same model: the same maximum
  EXPECT_EQ(alone[1].target, alone[2].target);

  const std::vector<TeamTarget> team = acquireTeam(loc, unknown, true);
  EXPECT_EQ(team[0].target, alone[0].target);  // the first robot knows of nobody
  EXPECT_NE(team[0].target, team[1].target);
  EXPECT_NE(team[0].target, team[2].target);
  EXPECT_NE(team[1].target, team[2].target);
  for (const TeamTarget& t : team)
    EXPECT_EQ(t.acquisition.size(), static_cast<Eigen::Index>(w.feasibleSet().size()));
  EXPECT_TRUE(loc.committedTargets().empty());  // nothing left behind

  // Robot 2 still drives to robot 0's new maximum: robot 0 must not get it, robot 1 neither.
  const std::vector<std::vector<world::Cell>> goals{{}, {}, {team[0].target}};
  const std::vector<TeamTarget> around = acquireTeam(loc, goals, true);
  EXPECT_NE(around[0].target, team[0].target);
  EXPECT_NE(around[1].target, team[0].target);
  EXPECT_NE(around[0].target, around[1].target);

  EXPECT_THROW(acquireTeam(loc, std::vector<std::vector<world::Cell>>(2), true), std::invalid_argument);
}
