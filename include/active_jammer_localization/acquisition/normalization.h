// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_NORMALIZATION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_NORMALIZATION_H

#include <Eigen/Dense>

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Min-max normalisation to [0, 1] for the planner's edge cost.
 *
 * Non-finite entries map to 0 (least attractive) and are ignored for min/max. A constant map (range below
 * 1e-12 * max(1, |max|)) or one without finite entries maps to all 0.5: neutral, so the A-UCB* edge cost
 * becomes a uniform factor and the planner degenerates to shortest paths.
 */
Eigen::VectorXd normalizeMinMax(const Eigen::VectorXd& values);

/** @brief Index of the largest finite entry (first on ties), or -1 if there is none. */
Eigen::Index argmax(const Eigen::VectorXd& values);

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_NORMALIZATION_H
