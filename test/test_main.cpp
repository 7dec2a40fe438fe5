// SPDX-License-Identifier: BSD-3-Clause
// Shared main for the core gtest binaries (one per module).
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
