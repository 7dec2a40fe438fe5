// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/planning/planner_factory.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>

#include "active_jammer_localization/planning/aucb_star_planner.h"

namespace active_jammer_localization
{
namespace planning
{
namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* const kAucbStarName = "AUCBStar";

namespace
{
using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Factory make()
{
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::vector<std::pair<std::string, Factory>>& registry()
{
  // Names are the OMPL class names, ompl::geometric::<name>, so users can look them up in OMPL's documentation; they
  // equal the planners' getName() except RRTsharp ("RRT#": '#' starts a YAML comment).
  // Not listed: the projection-based planners (KPIECE1 & co.): OMPL 1.5.2's default 2D projection aborts in them.
  static const std::vector<std::pair<std::string, Factory>> planners = {
      {kAucbStarName, make<AucbStarPlanner>()},
      {"RRTstar", make<og::RRTstar>()},
      {"PRMstar", make<og::PRMstar>()},
      {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"BITstar", make<og::BITstar>()},
      {"ABITstar", make<og::ABITstar>()},
      {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"SORRTstar", make<og::SORRTstar>()},
      {"RRTXstatic", make<og::RRTXstatic>()},
      {"RRTsharp", make<og::RRTsharp>()},
      {"LBTRRT", make<og::LBTRRT>()},
      {"FMT", make<og::FMT>()},
      {"BFMT", make<og::BFMT>()},
      {"SST", make<og::SST>()},
      {"RRT", make<og::RRT>()},
      {"RRTConnect", make<og::RRTConnect>()},
      {"PRM", make<og::PRM>()},
      {"LazyPRM", make<og::LazyPRM>()},
      {"EST", make<og::EST>()},
      {"BiEST", make<og::BiEST>()},
  };
  return planners;
}
}  // namespace

const std::vector<std::string>& geometricPlannerNames()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : registry())
      n.push_back(p.first);
    return n;
  }();
  return names;
}

void checkGeometricPlannerName(const std::string& name)
{
  for (const std::string& n : geometricPlannerNames())
    if (n == name)
      return;
  std::string known;
  for (const std::string& n : geometricPlannerNames())
    known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
}

ob::PlannerPtr makeGeometricPlanner(const std::string& name, const ob::SpaceInformationPtr& si)
{
  checkGeometricPlannerName(name);
  for (const auto& p : registry())
    if (p.first == name)
      return p.second(si);
  return nullptr;  // unreachable: checkGeometricPlannerName threw
}

}  // namespace planning
}  // namespace active_jammer_localization
