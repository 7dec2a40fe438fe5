// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <ompl/util/Console.h>

#include "active_jammer_localization/planning/aucb_star_planner.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/planner_factory.h"
#include "planning_test_utils.h"

using namespace active_jammer_localization::planning;

TEST(PlannerFactory, NamesAreThePlannersOwnNames)
{
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto si = makeGridSpaceInformation(ajl_test::makeOpenGrid(6, 6).feasible);
  const std::vector<std::string>& names = geometricPlannerNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), std::string(kAucbStarName));
  for (const char* required : {"RRTstar", "PRMstar", "LazyPRMstar", "BITstar"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  for (const std::string& name : names)
  {
    const ompl::base::PlannerPtr p = makeGeometricPlanner(name, si);
    ASSERT_TRUE(p) << name;
    // The OMPL class name is the planner's own name, except RRT# (whose '#' would start a YAML comment).
    EXPECT_EQ(p->getName(), name == "RRTsharp" ? std::string("RRT#") : name);
    EXPECT_NO_THROW(checkGeometricPlannerName(name));
  }
  EXPECT_NE(std::dynamic_pointer_cast<AucbStarPlanner>(makeGeometricPlanner("AUCBStar", si)), nullptr);
}

TEST(PlannerFactory, UnknownNameListsTheKnownOnes)
{
  const auto si = makeGridSpaceInformation(ajl_test::makeOpenGrid(3, 3).feasible);
  for (const char* bad : {"", "rrtstar", "A-UCB*", "RRT*"})
  {
    try
    {
      makeGeometricPlanner(bad, si);
      FAIL() << "'" << bad << "' must be rejected";
    }
    catch (const std::invalid_argument& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("unknown planner '" + std::string(bad) + "'"), std::string::npos) << what;
      for (const std::string& name : geometricPlannerNames())
        EXPECT_NE(what.find(name), std::string::npos) << name << " missing in: " << what;
    }
  }
}
