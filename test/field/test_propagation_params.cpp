// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "active_jammer_localization/field/propagation_params.h"

namespace field = active_jammer_localization::field;
namespace world = active_jammer_localization::world;

TEST(PropagationParams, FromScenarioTakesTheJammerAndTheReceiverHeight)
{
  world::Scenario s;
  field::Jammer j;
  j.position = {1.0, 2.0, 3.0};
  j.tx_power_dbm = 17.0;
  j.frequency_hz = 1227.6e6;
  s.measurement.receiver_height = 1.2;
  const field::PropagationParams q = field::PropagationParams::fromScenario(s, j);
  EXPECT_DOUBLE_EQ(q.tx_position[0], 1.0);
  EXPECT_DOUBLE_EQ(q.tx_position[1], 2.0);
  EXPECT_DOUBLE_EQ(q.tx_position[2], 3.0);
  EXPECT_DOUBLE_EQ(q.tx_power_dbm, 17.0);
  EXPECT_DOUBLE_EQ(q.frequency_hz, 1227.6e6);
  EXPECT_DOUBLE_EQ(q.receiver_height_m, 1.2);
  // Everything else keeps the model's defaults.
  EXPECT_DOUBLE_EQ(q.path_loss_exponent, field::PropagationParams().path_loss_exponent);
  EXPECT_DOUBLE_EQ(q.wall_loss_db, field::PropagationParams().wall_loss_db);
}
