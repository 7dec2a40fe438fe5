// SPDX-License-Identifier: BSD-3-Clause
// Private: the one Cholesky factorisation of the GP module (GpRegressor and PosteriorCache), not installed.
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_CHOLESKY_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_CHOLESKY_H

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
/** @brief In-place lower Cholesky factor of A (upper part untouched); false unless it succeeded with a finite
 *         diagonal. */
bool choleskyInPlace(Eigen::MatrixXd& A);

/**
 * @brief Lower Cholesky factor of the symmetric A in place, never failing: plain first, then with jitter
 *        jitter_start x mean(|diag A|) on the diagonal, x10 per step for jitter_steps steps, then eigenvalue
 *        clamping (GpParams::jitter_start, jitter_steps). Only the lower triangle of A is the factor afterwards.
 * @return how it succeeded and the absolute jitter added
 */
FactorStatus choleskyWithJitter(Eigen::MatrixXd& A, double jitter_start, int jitter_steps);

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_CHOLESKY_H
