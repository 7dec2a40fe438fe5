// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/duplicate_reading_filter.h"

#include <cstring>

namespace active_jammer_localization
{
DuplicateReadingFilter::DuplicateReadingFilter(std::size_t window) : window_(window)
{
}

DuplicateReadingFilter::Key DuplicateReadingFilter::keyOf(const world::Reading& r)
{
  // Bit patterns, not values: NaN (variance not reported) must equal itself, and -0.0 / 0.0 are different messages.
  const double v[5] = {r.time, r.x, r.y, r.rss_dbm, r.variance};
  Key k;
  std::memcpy(k.data(), v, sizeof(v));
  return k;
}

std::size_t DuplicateReadingFilter::KeyHash::operator()(const Key& k) const
{
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the five words
  for (std::uint64_t w : k)
  {
    h ^= w;
    h *= 1099511628211ull;
  }
  return static_cast<std::size_t>(h ^ (h >> 32));
}

bool DuplicateReadingFilter::contains(const world::Reading& reading) const
{
  return window_ > 0 && seen_.count(keyOf(reading)) > 0;
}

bool DuplicateReadingFilter::insert(const world::Reading& reading)
{
  if (window_ == 0)
    return true;
  const Key k = keyOf(reading);
  if (!seen_.insert(k).second)
    return false;
  order_.push_back(k);
  if (order_.size() > window_)
  {
    seen_.erase(order_.front());
    order_.pop_front();
  }
  return true;
}

void DuplicateReadingFilter::clear()
{
  seen_.clear();
  order_.clear();
}

}  // namespace active_jammer_localization
