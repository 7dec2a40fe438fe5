// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/team_acquisition.h"

#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace localization
{
std::vector<TeamTarget> acquireTeam(JammerLocalizer& loc, const std::vector<std::vector<world::Cell>>& goals,
                                    bool coordinated)
{
  const int robots = loc.robots();
  if (static_cast<int>(goals.size()) != robots)
    throw std::invalid_argument("acquireTeam: " + std::to_string(goals.size()) + " goals for " +
                                std::to_string(robots) + " robots");
  std::vector<TeamTarget> out(static_cast<std::size_t>(robots));
  for (int r = 0; r < robots; ++r)
  {
    loc.clearCommitments();
    if (coordinated)
      for (int s = 0; s < robots; ++s)
      {
        if (s != r)
          for (const world::Cell& g : goals[s])
            loc.commit(g, {g});
        if (s < r)
          loc.commit(out[s].target, {out[s].target});
      }
    TeamTarget& t = out[static_cast<std::size_t>(r)];
    t.acquire = loc.acquire(r);
    t.acquisition = loc.acquisitionMap();
    if (t.acquisition.size() == 0)
      throw std::invalid_argument("acquireTeam: the strategy '" + loc.params().strategy + "' has no acquisition map");
    Eigen::Index best = 0;
    t.acquisition.maxCoeff(&best);  // A-UCB*'s own target (committed targets hold the lowest value)
    t.target = t.acquire.target ? *t.acquire.target : loc.world().feasibleSet().cell(static_cast<std::size_t>(best));
  }
  loc.clearCommitments();
  return out;
}

}  // namespace localization
}  // namespace active_jammer_localization
