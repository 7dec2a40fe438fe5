// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/reading.h"

#include <cmath>

namespace active_jammer_localization
{
namespace world
{
ReadingValidity checkReading(const Reading& r, const GridGeometry& geometry)
{
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.rss_dbm) || std::abs(r.rss_dbm) > kMaxAbsDbm)
    return ReadingValidity::kNonFinite;
  if (!std::isnan(r.variance) && !(std::isfinite(r.variance) && r.variance > 0.0))
    return ReadingValidity::kBadVariance;
  if (!geometry.contains(geometry.cellAt(r.x, r.y)))
    return ReadingValidity::kOffMap;
  return ReadingValidity::kValid;
}

}  // namespace world
}  // namespace active_jammer_localization
