// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_DUPLICATE_READING_FILTER_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_DUPLICATE_READING_FILTER_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_set>

#include "active_jammer_localization/world/reading.h"

namespace active_jammer_localization
{
/**
 * @brief Remembers the last `window` accepted readings, bit for bit (time, position, value, variance), so gp_mapper
 *        can refuse a message it already took: a rosbag played twice, a relay that repeats. A real receiver never
 *        reports the same stamp twice, so a bit-identical reading is a copy. ROS-free; not thread-safe (the node
 *        guards it).
 */
class DuplicateReadingFilter
{
public:
  /** @param[in] window readings remembered (the oldest is forgotten beyond it); 0 = no check */
  explicit DuplicateReadingFilter(std::size_t window = 0);

  /** @brief Remember the reading. @return false (nothing remembered) when the same reading is already among the
   *          remembered ones */
  bool insert(const world::Reading& reading);
  /** @brief Whether insert() would refuse the reading. */
  bool contains(const world::Reading& reading) const;
  void clear();
  std::size_t size() const { return order_.size(); }
  std::size_t window() const { return window_; }

private:
  using Key = std::array<std::uint64_t, 5>;
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const;
  };
  static Key keyOf(const world::Reading& reading);

  std::size_t window_;
  std::unordered_set<Key, KeyHash> seen_;
  std::deque<Key> order_;  // oldest first
};

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_DUPLICATE_READING_FILTER_H
