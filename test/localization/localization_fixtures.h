// SPDX-License-Identifier: BSD-3-Clause
// The world the localization tests share: maps/tiny_canyon without an octree, loaded once per binary.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_LOCALIZATION_FIXTURES_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_LOCALIZATION_FIXTURES_H

#include <string>

#include "active_jammer_localization/world/world_model.h"

namespace ajl_localization_test
{
inline const active_jammer_localization::world::WorldModel& tinyWorld()
{
  namespace world = active_jammer_localization::world;
  static const world::WorldModel w = [] {
    world::WorldParams p;
    p.build_octree = false;
    return world::WorldModel::load(std::string(AJL_SOURCE_DIR) + "/maps/tiny_canyon", p);
  }();
  return w;
}
}  // namespace ajl_localization_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_LOCALIZATION_LOCALIZATION_FIXTURES_H
