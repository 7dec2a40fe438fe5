// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include <ompl/base/ScopedState.h>

#include "active_jammer_localization/planning/feasible_cell_state_sampler.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(FeasibleCellStateSampler, UniformSamplesAreValidAndCoverF)
{
  std::mt19937 rng(4);
  const auto g = ajl_test::makeRandomGrid(rng, 12, 10, 0.4);
  const auto si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  FeasibleCellStateSampler sampler(space);
  ob::ScopedState<> s(si->getStateSpace());
  std::set<int> seen;
  bool off_centre = false;
  for (int n = 0; n < 20000; ++n)
  {
    sampler.sampleUniform(s.get());
    const int k = space->indexOf(s.get());
    ASSERT_GE(k, 0) << "sample (" << s[0] << ", " << s[1] << ") outside F";
    ASSERT_TRUE(si->isValid(s.get()));
    seen.insert(k);
    off_centre = off_centre || std::abs(s[0] - g.geometry.centerX(g.feasible.cell(k).i)) > 0.1;
  }
  EXPECT_EQ(seen.size(), g.feasible.size());  // 20000 draws over < 120 cells reach every one
  EXPECT_TRUE(off_centre);
}

TEST(FeasibleCellStateSampler, NearAndGaussianSamplesStayInBounds)
{
  const auto g = ajl_test::makeOpenGrid(10, 10, 2.0);
  const auto si = makeGridSpaceInformation(g.feasible);
  FeasibleCellStateSampler sampler(gridSpaceOf(si));
  ob::ScopedState<> s(si->getStateSpace()), c(si->getStateSpace());
  c[0] = 1.0;
  c[1] = 19.0;
  for (int n = 0; n < 2000; ++n)
  {
    sampler.sampleUniformNear(s.get(), c.get(), 3.0);
    EXPECT_TRUE(si->satisfiesBounds(s.get()));
    EXPECT_LE(std::abs(s[0] - c[0]), 3.0);
    EXPECT_LE(std::abs(s[1] - c[1]), 3.0);
    sampler.sampleGaussian(s.get(), c.get(), 5.0);
    EXPECT_TRUE(si->satisfiesBounds(s.get()));
  }
}
