// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/field/measurement_simulator.h"
#include "field/field_fixtures.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

namespace
{
// smallGrid() field: value = -50 - i - 10 j on free cells.
field::FieldMapConstPtr smallField()
{
  const world::GridGeometry g = ajl_field_test::smallGrid();
  std::vector<double> v(g.cellCount());
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    const world::Cell c = g.cellOfLinear(k);
    v[k] = -50.0 - c.i - 10.0 * c.j;
  }
  return std::make_shared<field::FieldMap>(g, ajl_field_test::smallObstacles(), v);
}

field::MeasurementParams params(double variance, std::optional<double> floor = std::nullopt)
{
  field::MeasurementParams p;
  p.noise_variance = variance;
  p.floor_dbm = floor;
  return p;
}
}  // namespace

TEST(MeasurementSimulator, NoiseHasTheConfiguredMeanAndVariance)
{
  field::MeasurementSimulator sim(smallField(), params(2.5), 12345);
  const int n = 40000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const world::Reading r = sim.readCell({1, 2});
    EXPECT_DOUBLE_EQ(r.variance, 2.5);
    sum += r.rss_dbm;
    sum2 += r.rss_dbm * r.rss_dbm;
  }
  const double mean = sum / n;
  const double var = (sum2 - n * mean * mean) / (n - 1);
  // mean: 5 standard errors (sqrt(2.5 / n) = 0.0079 dB); variance: standard error 2.5 * sqrt(2 / n) = 0.0177.
  EXPECT_NEAR(mean, -71.0, 5.0 * std::sqrt(2.5 / n));
  EXPECT_NEAR(var, 2.5, 5.0 * 2.5 * std::sqrt(2.0 / n));
}

TEST(MeasurementSimulator, SameSeedSameReadings)
{
  field::MeasurementSimulator a(smallField(), params(2.5), 7);
  field::MeasurementSimulator b(smallField(), params(2.5), 7);
  field::MeasurementSimulator c(smallField(), params(2.5), 8);
  std::vector<double> first;
  bool any_differs = false;
  for (int k = 0; k < 50; ++k)
  {
    const double ya = a.readAt(-3.0, 11.0).rss_dbm;
    EXPECT_EQ(ya, b.readAt(-3.0, 11.0).rss_dbm);
    any_differs |= ya != c.readAt(-3.0, 11.0).rss_dbm;
    first.push_back(ya);
  }
  EXPECT_TRUE(any_differs);
  // The external-generator overloads draw the same sequence from an equally seeded generator (the evaluation's
  // trials rely on it), whichever cells are read.
  std::mt19937 rng(7), rng2(7);
  for (double y : first)
    EXPECT_EQ(y, a.readAt(-3.0, 11.0, rng).rss_dbm);
  const world::Cell cell = smallField()->geometry().cellAt(-3.0, 11.0);
  for (double y : first)
    EXPECT_EQ(y, a.readCell(cell, rng2).rss_dbm);
}

TEST(MeasurementSimulator, ReadCellReadsAtTheCellCentre)
{
  field::MeasurementSimulator sim(smallField(), params(2.5), 1);
  const world::Reading r = sim.readCell({3, 1});
  EXPECT_DOUBLE_EQ(r.x, -4.0 + 3.5 * 2.0);
  EXPECT_DOUBLE_EQ(r.y, 10.0 + 1.5 * 2.0);
  EXPECT_DOUBLE_EQ(r.variance, 2.5);
}

TEST(MeasurementSimulator, FloorIsAppliedBeforeTheNoise)
{
  // Cell (4, 3) has f = -84; with a floor at -80 the reading is -80 + noise and flagged as censored.
  field::MeasurementSimulator sim(smallField(), params(1.0, -80.0), 3);
  EXPECT_DOUBLE_EQ(sim.expected({4, 3}), -80.0);
  EXPECT_DOUBLE_EQ(sim.expected({0, 0}), -50.0);
  double sum = 0.0;
  const int n = 20000;
  EXPECT_TRUE(sim.atFloor({4, 3}));
  EXPECT_FALSE(sim.atFloor({0, 0}));
  for (int k = 0; k < n; ++k)
    sum += sim.readCell({4, 3}).rss_dbm;
  EXPECT_NEAR(sum / n, -80.0, 5.0 * std::sqrt(1.0 / n));
  // Without a floor nothing is censored.
  field::MeasurementSimulator open(smallField(), params(1.0), 3);
  EXPECT_FALSE(open.atFloor({4, 3}));
  EXPECT_DOUBLE_EQ(open.expected({4, 3}), -84.0);
}

TEST(MeasurementSimulator, ZeroVarianceGivesTheTrueValue)
{
  field::MeasurementSimulator sim(smallField(), params(0.0), 1);
  const world::Reading r = sim.readAt(1.5, 15.5);  // cell (2, 2)
  EXPECT_DOUBLE_EQ(r.rss_dbm, -72.0);
  EXPECT_DOUBLE_EQ(r.x, 1.5);
  EXPECT_DOUBLE_EQ(r.y, 15.5);
}

TEST(MeasurementSimulator, BadRequestsThrowAndDoNotAdvanceTheGenerator)
{
  field::MeasurementSimulator a(smallField(), params(2.5), 99);
  field::MeasurementSimulator b(smallField(), params(2.5), 99);
  EXPECT_THROW(a.readAt(100.0, 11.0), std::out_of_range);
  EXPECT_THROW(a.readCell({-1, 0}), std::out_of_range);
  EXPECT_THROW(a.readCell({2, 1}), std::invalid_argument);  // obstacle
  EXPECT_THROW(a.readAt(1.0, 13.0), std::invalid_argument);  // obstacle
  EXPECT_THROW(a.expected({3, 2}), std::invalid_argument);
  EXPECT_THROW(a.atFloor({3, 2}), std::invalid_argument);
  EXPECT_EQ(a.readCell({0, 0}).rss_dbm, b.readCell({0, 0}).rss_dbm);
}

TEST(MeasurementSimulator, RejectsBadParameters)
{
  EXPECT_THROW(field::MeasurementSimulator(nullptr, params(2.5), 1), std::invalid_argument);
  EXPECT_THROW(field::MeasurementSimulator(smallField(), params(-1.0), 1), std::invalid_argument);
  EXPECT_THROW(field::MeasurementSimulator(smallField(), params(std::nan("")), 1), std::invalid_argument);
  EXPECT_THROW(field::MeasurementSimulator(smallField(), params(1.0, std::nan("")), 1), std::invalid_argument);
}

TEST(MeasurementSimulator, ParamsFromScenario)
{
  world::MeasurementSpec spec;
  spec.noise_variance = 4.0;
  spec.floor_dbm = -105.0;
  const field::MeasurementParams p = field::MeasurementParams::fromScenario(spec);
  EXPECT_DOUBLE_EQ(p.noise_variance, 4.0);
  ASSERT_TRUE(p.floor_dbm.has_value());
  EXPECT_DOUBLE_EQ(*p.floor_dbm, -105.0);
}
