// SPDX-License-Identifier: BSD-3-Clause
#include "cholesky.h"

#include <algorithm>

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
bool choleskyInPlace(Eigen::MatrixXd& A)
{
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(A);
  return llt.info() == Eigen::Success && A.diagonal().allFinite();
}

FactorStatus choleskyWithJitter(Eigen::MatrixXd& A, double jitter_start, int jitter_steps)
{
  FactorStatus st;
  const Eigen::MatrixXd A0 = A;
  if (choleskyInPlace(A))
  {
    st.decomposition = Decomposition::kLlt;
    return st;
  }
  const double scale = std::max(A0.diagonal().cwiseAbs().mean(), 1e-300);
  double jitter = jitter_start * scale;
  for (int step = 0; step < jitter_steps; ++step, jitter *= 10.0)
  {
    A = A0;
    A.diagonal().array() += jitter;
    if (choleskyInPlace(A))
    {
      st.decomposition = Decomposition::kLltJitter;
      st.jitter = jitter;
      return st;
    }
  }
  // Last resort: clamp the spectrum (symmetric part) and factor the repaired matrix.
  const double floor_value = jitter;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (A0 + A0.transpose()));
  Eigen::VectorXd ev = es.eigenvalues();
  if (es.info() != Eigen::Success || !ev.allFinite())
  {
    ev = Eigen::VectorXd::Constant(A0.rows(), floor_value);
    A = Eigen::MatrixXd::Identity(A0.rows(), A0.rows()) * floor_value;
  }
  else
  {
    ev = ev.cwiseMax(floor_value);
    A = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  }
  A.diagonal().array() += 1e-12 * scale;
  if (!choleskyInPlace(A))
  {
    A = (Eigen::VectorXd::Constant(A0.rows(), std::sqrt(floor_value))).asDiagonal();
  }
  st.decomposition = Decomposition::kEigenClamp;
  st.jitter = floor_value;
  return st;
}

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization
