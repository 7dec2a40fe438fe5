// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_METRICS_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_METRICS_H

#include <vector>

#include "active_jammer_localization/field/ground_truth.h"
#include "active_jammer_localization/localization/jammer_localizer.h"

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief Distance in the map plane from (x, y) to the nearest true jammer [m]; NaN when there is no jammer.
 * @param[in] x, y map frame [m]
 */
double nearestJammerDistance(const std::vector<field::Jammer>& jammers, double x, double y);

/**
 * @brief Error of a localizer estimate (BOE, SME, theta): its distance to the nearest true jammer [m]
 *        (DESIGN.md: with several jammers, boe_m/sme_m stay the distance to the nearest one). NaN when the
 *        estimate is not valid or there is no jammer.
 */
double estimateError(const localization::Estimate& estimate, const std::vector<field::Jammer>& jammers);

/** @brief Median and quartiles, linear interpolation between order statistics (numpy's default). */
struct Quantiles
{
  double median = 0.0;
  double q25 = 0.0;
  double q75 = 0.0;
  int count = 0;  //!< finite values used
};

/** @brief Quantile q in [0, 1] of the finite values (NaN when there are none). */
double quantile(std::vector<double> values, double q);
/** @brief Median, q25, q75 of the finite values (count = 0 and NaNs when there are none). */
Quantiles quantiles(const std::vector<double>& values);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_METRICS_H
