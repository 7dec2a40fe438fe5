// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/mean_function.h"

namespace active_jammer_localization
{
namespace gp
{
std::vector<Eigen::VectorXd> MeanFunction::startPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int count,
                                                       std::mt19937& rng) const
{
  (void)X;
  (void)y;
  const Eigen::VectorXd lo = lowerBounds(), hi = upperBounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> starts;
  for (int i = 0; i < count; ++i)
  {
    Eigen::VectorXd p(lo.size());
    for (Eigen::Index k = 0; k < p.size(); ++k)
    {
      p(k) = lo(k) + (hi(k) - lo(k)) * u(rng);
    }
    starts.push_back(p);
  }
  return starts;
}

}  // namespace gp
}  // namespace active_jammer_localization
