// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/floor_readings.h"

using namespace active_jammer_localization::gp;

TEST(FloorReadings, MaskAndNoiseScale)
{
  Eigen::VectorXd y(4);
  y << -110.0, -107.5, -106.0, -60.0;
  FloorNoiseParams p;
  p.band_db = 3.0;
  p.noise_factor = 7.0;
  const auto mask = floorMask(y, -110.0, p);
  EXPECT_TRUE(mask(0));
  EXPECT_TRUE(mask(1));
  EXPECT_FALSE(mask(2));
  EXPECT_FALSE(mask(3));
  const Eigen::VectorXd w = floorNoiseScale(y, -110.0, p);
  EXPECT_EQ(w(0), 7.0);
  EXPECT_EQ(w(3), 1.0);
  EXPECT_TRUE(floorNoiseScale(y, std::nullopt, p).isOnes());
}

TEST(FloorReadings, OneReadingAtTheBandEdge)
{
  FloorNoiseParams p;  // band 3.2 dB, factor 10
  EXPECT_TRUE(isFloorReading(-110.0 + p.band_db, -110.0, p));  // exactly floor + band
  EXPECT_FALSE(isFloorReading(-106.7, -110.0, p));
  EXPECT_FALSE(isFloorReading(-200.0, std::nullopt, p));
  EXPECT_EQ(floorNoiseScale(-110.0, -110.0, p), 10.0);
  EXPECT_EQ(floorNoiseScale(-90.0, -110.0, p), 1.0);
}
