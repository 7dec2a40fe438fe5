// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_TIMING_WINDOW_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_TIMING_WINDOW_H

#include <cstddef>
#include <deque>

namespace active_jammer_localization
{
/**
 * @brief The last `capacity` durations (e.g. gp_mapper's update times [ms]) and their percentiles: what `~status`
 *        and `/diagnostics` report and what the soak harness prints. Not thread-safe (the node guards it).
 */
class TimingWindow
{
public:
  /** @param[in] capacity durations kept (>= 1; the oldest is dropped beyond it) */
  explicit TimingWindow(std::size_t capacity = 100);

  void add(double value);
  void clear() { values_.clear(); }
  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  std::size_t capacity() const { return capacity_; }

  /** @brief Nearest-rank percentile: the smallest kept value that at least a fraction q of the kept values do not
   *         exceed (q in [0, 1]; q = 1 is the maximum). 0 when empty. */
  double percentile(double q) const;
  double max() const { return percentile(1.0); }

private:
  std::size_t capacity_;
  std::deque<double> values_;
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_TIMING_WINDOW_H
