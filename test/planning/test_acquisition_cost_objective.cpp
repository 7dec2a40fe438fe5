// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "active_jammer_localization/planning/acquisition_cost_objective.h"
#include "active_jammer_localization/planning/grid_space_information.h"
#include "active_jammer_localization/planning/grid_state_space.h"
#include "planning_test_utils.h"

namespace ob = ompl::base;
using namespace active_jammer_localization::planning;
namespace world = active_jammer_localization::world;

TEST(AcquisitionCostObjective, NormalisesMinMax)
{
  Eigen::VectorXd raw(3);
  raw << 3.0, 5.0, 7.0;
  const Eigen::VectorXd a = normalizeAcquisition(raw);
  EXPECT_DOUBLE_EQ(a[0], 0.0);
  EXPECT_DOUBLE_EQ(a[1], 0.5);
  EXPECT_DOUBLE_EQ(a[2], 1.0);
  EXPECT_TRUE(normalizeAcquisition(Eigen::VectorXd::Constant(4, -2.5)).isZero());
  raw[1] = std::nan("");
  EXPECT_THROW(normalizeAcquisition(raw), std::invalid_argument);
  raw[1] = INFINITY;
  EXPECT_THROW(normalizeAcquisition(raw), std::invalid_argument);
}

TEST(AcquisitionCostObjective, RejectsNonPositiveCosts)
{
  EXPECT_NO_THROW(validateLambdas(1.0, 0.0));
  EXPECT_NO_THROW(validateLambdas(1.0, 0.99));
  EXPECT_THROW(validateLambdas(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(validateLambdas(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(validateLambdas(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(validateLambdas(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(validateLambdas(0.0, 0.0), std::invalid_argument);

  const auto g = ajl_test::makeOpenGrid(4, 4);
  const auto si = makeGridSpaceInformation(g.feasible);
  EXPECT_THROW(AcquisitionCostObjective(si, g.acquisition, 1.0, 1.5), std::invalid_argument);
  EXPECT_THROW(AcquisitionCostObjective(si, Eigen::VectorXd::Zero(3), 1.0, 0.5), std::invalid_argument);
  auto plain = std::make_shared<ob::RealVectorStateSpace>(2);
  plain->setBounds(0.0, 1.0);
  EXPECT_THROW(AcquisitionCostObjective(std::make_shared<ob::SpaceInformation>(plain), g.acquisition, 1.0, 0.5),
               std::invalid_argument);
}

TEST(AcquisitionCostObjective, MotionCostIsThePaperEdgeCost)
{
  std::mt19937 rng(1);
  const auto g = ajl_test::makeRandomGrid(rng, 12, 9, 0.2, 2.0);
  const auto si = makeGridSpaceInformation(g.feasible);
  const auto* space = gridSpaceOf(si);
  const double ll = 1.5, li = 0.9;
  AcquisitionCostObjective obj(si, g.acquisition, ll, li);
  const Eigen::VectorXd a = ajl_test::normalise(g.acquisition);
  ob::ScopedState<> s1(si->getStateSpace()), s2(si->getStateSpace());
  std::uniform_int_distribution<int> cell(0, static_cast<int>(g.feasible.size()) - 1);
  int edges = 0;
  for (int k = 0; k < static_cast<int>(g.feasible.size()); ++k)
  {
    const world::Cell c = g.feasible.cell(k);
    space->setIndex(s1.get(), k);
    EXPECT_NEAR(obj.stateCost(s1.get()).value(), ll - li * a[k], 1e-12);
    for (const world::Cell d : {world::Cell{1, 0}, world::Cell{1, 1}, world::Cell{0, 1}, world::Cell{-1, 1}})
    {
      const int nb = g.feasible.indexOf(world::Cell{c.i + d.i, c.j + d.j});
      if (nb < 0)
        continue;
      space->setIndex(s2.get(), nb);
      const double len = std::sqrt(double(d.i * d.i + d.j * d.j)) * 2.0;
      const double paper = (ll - li * 0.5 * (a[k] + a[nb])) * len;  // Sec. 3.3 edge cost
      EXPECT_NEAR(obj.motionCost(s1.get(), s2.get()).value(), paper, 1e-12);
      EXPECT_GT(obj.motionCost(s1.get(), s2.get()).value(), 0.0);
      ++edges;
    }
    // Admissible heuristic: (lambda_len - lambda_info) x Euclidean distance, never above a true edge cost.
    const int other = cell(rng);
    space->setIndex(s2.get(), other);
    EXPECT_NEAR(obj.motionCostHeuristic(s1.get(), s2.get()).value(), (ll - li) * si->distance(s1.get(), s2.get()),
                1e-12);
  }
  EXPECT_GT(edges, 100);
  // Outside F the factor is lambda_len (a = 0).
  s1->as<ob::RealVectorStateSpace::StateType>()->values[0] = -1e3;
  EXPECT_DOUBLE_EQ(obj.stateCost(s1.get()).value(), ll);
  EXPECT_DOUBLE_EQ(obj.minCostFactor(), ll - li);
}
