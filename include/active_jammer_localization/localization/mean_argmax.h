// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_MEAN_ARGMAX_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_MEAN_ARGMAX_H

#include <Eigen/Core>

namespace active_jammer_localization
{
namespace localization
{
/** @brief F index of the largest posterior mean (first on ties), -1 when none is finite. The SME estimate. */
int meanArgmax(const Eigen::VectorXd& mean);

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_MEAN_ARGMAX_H
