// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/timing_window.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace active_jammer_localization
{
TimingWindow::TimingWindow(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void TimingWindow::add(double value)
{
  values_.push_back(value);
  while (values_.size() > capacity_)
    values_.pop_front();
}

double TimingWindow::percentile(double q) const
{
  if (values_.empty())
    return 0.0;
  std::vector<double> v(values_.begin(), values_.end());
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size()));
  return v[static_cast<std::size_t>(std::max(rank, 1.0)) - 1];
}

}  // namespace active_jammer_localization
