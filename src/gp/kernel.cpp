// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/kernel.h"

#include <cmath>

namespace active_jammer_localization
{
namespace gp
{
Eigen::MatrixXd SpectralFeatures::evaluate(const Eigen::MatrixXd& X) const
{
  Eigen::MatrixXd phase = X * frequencies.transpose();  // n x M
  phase.rowwise() += phases.transpose();
  Eigen::MatrixXd phi = phase.array().cos().matrix();
  phi *= (std::sqrt(2.0) * amplitudes).asDiagonal();
  return phi;
}

void KernelWorkspace::prepare(const Eigen::MatrixXd& rows)
{
  X = rows;
  const Eigen::Index n = rows.rows();
  sq_diff.assign(static_cast<std::size_t>(rows.cols()), Eigen::MatrixXd());
  for (Eigen::Index d = 0; d < rows.cols(); ++d)
  {
    Eigen::MatrixXd& D = sq_diff[static_cast<std::size_t>(d)];
    D.resize(n, n);
    const Eigen::VectorXd c = rows.col(d);
    for (Eigen::Index q = 0; q < n; ++q)
    {
      D.col(q) = (c.array() - c(q)).square().matrix();
    }
  }
  terms.clear();
}

Eigen::VectorXd Kernel::sampleLogParams(std::mt19937& rng) const
{
  const Eigen::VectorXd lo = lowerBounds();
  const Eigen::VectorXd hi = upperBounds();
  Eigen::VectorXd p(lo.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Eigen::Index i = 0; i < p.size(); ++i)
  {
    p(i) = lo(i) + (hi(i) - lo(i)) * u(rng);
  }
  return p;
}

}  // namespace gp
}  // namespace active_jammer_localization
