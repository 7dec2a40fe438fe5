// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_METRICS_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_METRICS_H

#include <vector>

#include <Eigen/Core>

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

/** @brief OSPA cutoff of iterations.csv's ospa_m [m] (DESIGN.md). */
constexpr double kOspaCutoffM = 20.0;
/** @brief Radius of found_3m [m]. */
constexpr double kFoundRadiusM = 3.0;

/** @brief How well a set of estimates matches the set of true jammers. */
struct SetErrors
{
  int jammers = 0;    //!< true jammers
  int estimates = 0;  //!< estimates
  double ospa_m = 0.0;  //!< OSPA distance, order 1 [m]
  /** @brief Per true jammer: the estimate the OSPA assignment pairs it with, -1 none. */
  std::vector<int> assigned;
  /** @brief The true jammers (their indices in the scenario's list, ascending) paired with an estimate within the
   *         found radius. */
  std::vector<int> found;
};

/**
 * @brief OSPA of order 1 (Schuhmacher, Vo and Vo 2008) between the true jammers (map plane) and estimate positions,
 *        and the jammers found: with m <= n points in the smaller and larger set,
 *        OSPA = (min over assignments of sum_i min(c, d_i) + c (n - m)) / n; 0 when both sets are empty, c when one
 *        is. The assignment minimising the sum (optimalAssignment()) also gives `found`: the true jammers it pairs
 *        with an estimate at most found_radius_m away.
 * @param[in] estimates positions in the map frame [m]
 * @param[in] cutoff_m c [m], > 0
 * @param[in] found_radius_m [m]
 */
SetErrors setErrors(const std::vector<field::Jammer>& jammers, const std::vector<Eigen::Vector2d>& estimates,
                    double cutoff_m = kOspaCutoffM, double found_radius_m = kFoundRadiusM);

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
