// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_ESTIMATE_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_ESTIMATE_H

#include <limits>

#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief A position estimate. */
struct Estimate
{
  bool valid = false;
  world::Cell cell;   //!< grid cell of the estimate
  double x = 0.0;     //!< map frame [m] (cell centre, or the continuous theta)
  double y = 0.0;
};

/**
 * @brief One jammer the localizer reports (docs/LOCALIZATION.md, "Several jammers"): a peak of the posterior mean
 *        whose best reading rises above the floor and that no stronger estimate explains as a multipath lobe.
 *
 * The first estimate of Estimates::jammers is the single estimate of the paper's loop: its BOE is Estimates::boe,
 * its SME Estimates::sme and its region radius Estimates::region_radius_m.
 */
struct JammerEstimate
{
  Estimate boe;  //!< best reading of the peak: the highest usable reading in the peak's basin (first: the best one)
  Estimate sme;  //!< the peak of the posterior mean
  double peak_dbm = std::numeric_limits<double>::quiet_NaN();  //!< value of the BOE reading [dBm]
  double prominence_db = std::numeric_limits<double>::quiet_NaN();  //!< mean at the peak over its saddle [dB]
  /** @brief Max distance SME -> credible-region cell [m]; NaN without variance (rm, ris). */
  double region_radius_m = std::numeric_limits<double>::quiet_NaN();
  /** @brief P(f(SME) > max(saddle, floor + margin)) under the posterior at the SME cell, in [0, 1]; NaN without
   *         variance (rm, ris). */
  double confidence = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_ESTIMATE_H
