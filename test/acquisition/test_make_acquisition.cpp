// SPDX-License-Identifier: BSD-3-Clause
#include <stdexcept>

#include <gtest/gtest.h>

#include "active_jammer_localization/acquisition/make_acquisition.h"
#include "active_jammer_localization/acquisition/ucb_acquisition.h"

using namespace active_jammer_localization;

TEST(MakeAcquisition, ByName)
{
  const acquisition::AcquisitionFunctionPtr ucb = acquisition::makeAcquisition("ucb", 1.5);
  EXPECT_EQ(ucb->name(), "ucb");
  EXPECT_EQ(dynamic_cast<const acquisition::UcbAcquisition&>(*ucb).kappa(), 1.5);
  EXPECT_EQ(acquisition::makeAcquisition("ei")->name(), "ei");
  EXPECT_EQ(acquisition::makeAcquisition("pi")->name(), "pi");
  EXPECT_EQ(acquisition::makeAcquisition("thompson", 2.0, 3)->name(), "thompson");
  EXPECT_THROW(acquisition::makeAcquisition("bogus"), std::invalid_argument);
  EXPECT_THROW(acquisition::makeAcquisition("ucb", -1.0), std::invalid_argument);
}
