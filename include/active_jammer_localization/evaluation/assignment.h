// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ASSIGNMENT_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ASSIGNMENT_H

#include <vector>

#include <Eigen/Core>

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief Minimum-cost assignment of a rectangular cost matrix (the Hungarian method with potentials, O(r^2 c) for
 *        r <= c; a matrix with more rows than columns is solved transposed).
 * @param[in] cost r x c finite costs
 * @return per row the column assigned to it, -1 for the rows left over when r > c; every column is used at most once
 *         and min(r, c) rows are assigned, with the least total cost
 * @throw std::invalid_argument when a cost is not finite
 */
std::vector<int> optimalAssignment(const Eigen::MatrixXd& cost);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ASSIGNMENT_H
