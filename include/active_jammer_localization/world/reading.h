// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_READING_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_READING_H

#include <limits>

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief One received-power reading in the map frame: what a receiver reports, what the simulators produce, what
 *        the localizer ingests and what the reading log stores. The one reading type of the package.
 */
struct Reading
{
  double x = 0.0;        //!< map frame [m]
  double y = 0.0;        //!< map frame [m]
  double rss_dbm = 0.0;  //!< received jammer power (or a dB jamming indicator) [dBm]
  /** @brief Reported noise variance [dB^2]; NaN = not reported (the localizer uses its nominal noise). */
  double variance = std::numeric_limits<double>::quiet_NaN();
  double time = 0.0;     //!< [s] (ROS time in the nodes, iteration-based in the evaluation)
};

/** @brief Largest |rss_dbm| a reading may have [dBm]: no receiver reports more, and squares of much larger values
 *         overflow the standardisation. */
constexpr double kMaxAbsDbm = 1000.0;

/** @brief Whether a reading can enter a model of the grid (checkReading()). */
enum class ReadingValidity
{
  kValid,
  kNonFinite,    //!< NaN/inf position or value, or |value| > kMaxAbsDbm
  kBadVariance,  //!< a variance <= 0 or inf (NaN = not reported)
  kOffMap        //!< position outside the grid
};

/**
 * @brief The checks a reading must pass before it enters a model: finite position and value (|value| <= kMaxAbsDbm),
 *        a variance that is NaN (not reported) or finite and > 0, a position inside the grid. Readings on obstacles are valid.
 */
ReadingValidity checkReading(const Reading& reading, const GridGeometry& geometry);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_READING_H
