// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_METRICS_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_METRICS_H

#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/world/feasible_set.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief Index of the largest reading (first on ties), -1 when empty or all non-finite. The BOE estimate. */
int bestObservedIndex(const std::vector<double>& readings);

/** @brief F index of the largest posterior mean (first on ties), -1 when none is finite. The SME estimate. */
int meanArgmax(const Eigen::VectorXd& mean);

/** @brief Distance from the jammer (x, y) [m] to the centre of cell c [m]. */
double cellError(const world::GridGeometry& geometry, const world::Cell& c, double jammer_x, double jammer_y);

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

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_METRICS_H
