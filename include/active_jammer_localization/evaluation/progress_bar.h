// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PROGRESS_BAR_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PROGRESS_BAR_H

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief "12m05s" below an hour, "1h02m" above, "--" for a negative or non-finite duration [s]. */
std::string formatDuration(double seconds);

/**
 * @brief Progress of a run with an ETA: "[=====     ] 12/40 trials, 0m31s elapsed, ETA 1m12s".
 *
 * On a terminal the line is rewritten in place (at most every 0.5 s); otherwise a new line at most every 10 s.
 * The last task always prints its line. Thread-safe.
 */
class ProgressBar
{
public:
  /**
   * @param[in] log where the bar goes (stderr in ajl_eval)
   * @param[in] total number of tasks
   * @param[in] enabled false: advance() only counts
   * @param[in] terminal rewrite one line with '\r' instead of printing lines
   */
  ProgressBar(std::ostream& log, std::size_t total, bool enabled, bool terminal);

  /** @brief One task finished. */
  void advance();
  std::size_t done() const;

private:
  void print(bool last);

  std::ostream& log_;
  std::size_t total_;
  bool enabled_;
  bool terminal_;
  std::size_t done_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  mutable std::mutex mutex_;
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PROGRESS_BAR_H
