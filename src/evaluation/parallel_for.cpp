// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace active_jammer_localization
{
namespace evaluation
{
void parallelFor(std::size_t count, int jobs, const std::function<void(std::size_t)>& task)
{
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr first_error;
  auto worker = [&]() {
    for (;;)
    {
      const std::size_t i = next.fetch_add(1);
      if (i >= count || failed.load())
        return;
      try
      {
        task(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failed.exchange(true))
          first_error = std::current_exception();
        return;
      }
    }
  };
  const int threads = static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(std::max(jobs, 1), count)));
  std::vector<std::thread> pool;
  for (int j = 0; j < threads; ++j)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
  if (first_error)
    std::rethrow_exception(first_error);
}

}  // namespace evaluation
}  // namespace active_jammer_localization
