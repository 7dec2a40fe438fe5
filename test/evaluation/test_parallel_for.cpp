// SPDX-License-Identifier: BSD-3-Clause
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/parallel_for.h"

using active_jammer_localization::evaluation::parallelFor;

TEST(ParallelFor, RunsEveryIndexOnce)
{
  for (int jobs : {0, 1, 3, 50})
  {
    std::vector<std::atomic<int>> hits(37);
    parallelFor(hits.size(), jobs, [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i)
      EXPECT_EQ(hits[i].load(), 1) << "jobs " << jobs << " index " << i;
  }
  parallelFor(0, 4, [](std::size_t) { FAIL() << "no task expected"; });
}

TEST(ParallelFor, TheFirstErrorStopsNewTasksAndIsRethrown)
{
  std::atomic<int> started{0};
  try
  {
    parallelFor(1000, 1, [&](std::size_t i) {
      ++started;
      if (i == 3)
        throw std::runtime_error("task 3 failed");
    });
    ADD_FAILURE() << "no exception";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "task 3 failed");
  }
  EXPECT_EQ(started.load(), 4);  // one thread: tasks 0..3, then nothing more
}
