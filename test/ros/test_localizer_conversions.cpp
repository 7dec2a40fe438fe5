// SPDX-License-Identifier: BSD-3-Clause
// FloatGrid encodings (localizer_conversions.h): the full float64 grid and the compact float32 values over F.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "active_jammer_localization/ros/localizer_conversions.h"

namespace ajl = active_jammer_localization;

namespace
{
const ajl::world::WorldModel& tiny()
{
  static const ajl::world::WorldModel w = [] {
    ajl::world::WorldParams p;
    p.build_octree = false;
    return ajl::world::WorldModel::load(std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon", p);
  }();
  return w;
}
}  // namespace

TEST(LocalizerConversions, FloatGridRoundTripsInBothEncodings)
{
  const ajl::world::WorldModel& w = tiny();
  const std::size_t nF = w.feasibleSet().size();
  Eigen::VectorXd values(static_cast<Eigen::Index>(nF));
  for (std::size_t k = 0; k < nF; ++k)
    values[static_cast<Eigen::Index>(k)] = -60.0 + 0.001 * static_cast<double>(k);

  const ajl::FloatGrid full = ajl::toFloatGrid(w, values, "acquisition", "dBm", "map", ros::Time(1));
  EXPECT_EQ(full.data.size(), w.geometry().cellCount());
  EXPECT_TRUE(full.feasible32.empty());
  const ajl::FloatGrid compact = ajl::toFloatGrid(w, values, "acquisition", "dBm", "map", ros::Time(1),
                                                  ajl::GridEncoding::kFeasibleFloat);
  EXPECT_TRUE(compact.data.empty());
  ASSERT_EQ(compact.feasible32.size(), nF);
  EXPECT_EQ(static_cast<int>(compact.info.width), w.geometry().nx);  // the geometry is the same

  Eigen::VectorXd back;
  std::string error;
  ASSERT_TRUE(ajl::fromFloatGrid(w, full, back, error)) << error;
  EXPECT_EQ(back, values);
  ASSERT_TRUE(ajl::fromFloatGrid(w, compact, back, error)) << error;
  EXPECT_LT((back - values).cwiseAbs().maxCoeff(), 1e-4);  // single precision at -60 dBm

  ajl::FloatGrid short_grid = compact;
  short_grid.feasible32.pop_back();
  EXPECT_FALSE(ajl::fromFloatGrid(w, short_grid, back, error));
  EXPECT_NE(error.find("feasible32 has"), std::string::npos) << error;
  ajl::FloatGrid bad = compact;
  bad.feasible32[3] = std::nanf("");
  EXPECT_FALSE(ajl::fromFloatGrid(w, bad, back, error));
  EXPECT_NE(error.find("non-finite"), std::string::npos) << error;
}
