// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/assignment.h"

#include <limits>
#include <stdexcept>

namespace active_jammer_localization
{
namespace evaluation
{
std::vector<int> optimalAssignment(const Eigen::MatrixXd& cost)
{
  if (!cost.allFinite())
    throw std::invalid_argument("optimalAssignment: every cost must be finite");
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  if (rows > cols)
  {
    const std::vector<int> by_column = optimalAssignment(cost.transpose());
    std::vector<int> out(static_cast<std::size_t>(rows), -1);
    for (int c = 0; c < cols; ++c)
      out[static_cast<std::size_t>(by_column[static_cast<std::size_t>(c)])] = c;
    return out;
  }
  // Shortest augmenting paths with row/column potentials u, v (Kuhn-Munkres in the Jonker-Volgenant form); index 0
  // is a virtual column, rows and columns are 1-based inside.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(rows) + 1, 0.0), v(static_cast<std::size_t>(cols) + 1, 0.0);
  std::vector<int> row_of(static_cast<std::size_t>(cols) + 1, 0), way(static_cast<std::size_t>(cols) + 1, 0);
  for (int i = 1; i <= rows; ++i)
  {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> min_to(static_cast<std::size_t>(cols) + 1, inf);
    std::vector<bool> used(static_cast<std::size_t>(cols) + 1, false);
    do
    {
      used[static_cast<std::size_t>(j0)] = true;
      const int i0 = row_of[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j)
      {
        if (used[static_cast<std::size_t>(j)])
          continue;
        const double reduced = cost(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (reduced < min_to[static_cast<std::size_t>(j)])
        {
          min_to[static_cast<std::size_t>(j)] = reduced;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (min_to[static_cast<std::size_t>(j)] < delta)
        {
          delta = min_to[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j)
        if (used[static_cast<std::size_t>(j)])
        {
          u[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        }
        else
          min_to[static_cast<std::size_t>(j)] -= delta;
      j0 = j1;
    } while (row_of[static_cast<std::size_t>(j0)] != 0);
    do  // augment along the path back to the virtual column
    {
      const int j1 = way[static_cast<std::size_t>(j0)];
      row_of[static_cast<std::size_t>(j0)] = row_of[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> out(static_cast<std::size_t>(rows), -1);
  for (int j = 1; j <= cols; ++j)
    if (row_of[static_cast<std::size_t>(j)] > 0)
      out[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)] - 1)] = j - 1;
  return out;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
