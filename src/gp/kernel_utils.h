// SPDX-License-Identifier: BSD-3-Clause
// Private helpers shared by the stationary kernels (not installed).
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_UTILS_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_UTILS_H

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
/** @brief R(i, j) = sum_d (X1(i, d) - X2(j, d))^2 / l_d^2, computed column by column (contiguous, no cancellation). */
inline Eigen::MatrixXd scaledSqDist(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2, const Eigen::VectorXd& l)
{
  if (X1.cols() != l.size() || X2.cols() != l.size())
  {
    throw std::invalid_argument("kernel: feature dimension " + std::to_string(X1.cols()) + "/" +
                                std::to_string(X2.cols()) + " does not match the kernel's " +
                                std::to_string(l.size()));
  }
  const Eigen::Index m = X1.rows(), n = X2.rows(), d = X1.cols();
  Eigen::MatrixXd A = X1 * l.cwiseInverse().asDiagonal();
  Eigen::MatrixXd B = X2 * l.cwiseInverse().asDiagonal();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, n);
  for (Eigen::Index j = 0; j < n; ++j)
  {
    double* r = R.col(j).data();
    for (Eigen::Index k = 0; k < d; ++k)
    {
      const double b = B(j, k);
      const double* a = A.col(k).data();
      for (Eigen::Index i = 0; i < m; ++i)
      {
        const double t = a[i] - b;
        r[i] += t * t;
      }
    }
  }
  return R;
}

/** @brief Sum over d of sq_diff[d] / l_d^2 (the Gram-matrix version of scaledSqDist). */
inline Eigen::MatrixXd scaledSqDist(const std::vector<Eigen::MatrixXd>& sq_diff, const Eigen::VectorXd& l)
{
  if (static_cast<Eigen::Index>(sq_diff.size()) != l.size())
  {
    throw std::invalid_argument("kernel: workspace dimension does not match the kernel's");
  }
  Eigen::MatrixXd R = sq_diff[0] / (l(0) * l(0));
  for (std::size_t k = 1; k < sq_diff.size(); ++k)
  {
    R += sq_diff[k] / (l(static_cast<Eigen::Index>(k)) * l(static_cast<Eigen::Index>(k)));
  }
  return R;
}

inline void checkFinite(const Eigen::VectorXd& p, Eigen::Index expected, const char* who)
{
  if (p.size() != expected)
  {
    throw std::invalid_argument(std::string(who) + ": expected " + std::to_string(expected) + " log parameters, got " +
                                std::to_string(p.size()));
  }
  if (!p.allFinite())
  {
    throw std::invalid_argument(std::string(who) + ": non-finite log parameter");
  }
}

/** @brief [log s^2, log l_1 .. log l_d]: the log-parameter layout of every single ARD kernel (SE, Matern). */
inline Eigen::VectorXd ardLogParams(double variance, const Eigen::VectorXd& lengthscales)
{
  Eigen::VectorXd p(lengthscales.size() + 1);
  p(0) = std::log(variance);
  p.tail(lengthscales.size()) = lengthscales.array().log().matrix();
  return p;
}

/** @brief Inverse of ardLogParams, after checking size and finiteness (message prefixed by `who`). */
inline void setArdLogParams(const Eigen::VectorXd& log_params, const char* who, double& variance,
                            Eigen::VectorXd& lengthscales)
{
  const Eigen::Index dim = lengthscales.size();
  checkFinite(log_params, dim + 1, who);
  variance = std::exp(log_params(0));
  lengthscales = log_params.tail(dim).array().exp().matrix();
}

/** @brief Names matching ardLogParams. */
inline std::vector<std::string> ardParamNames(int dim)
{
  std::vector<std::string> names{"log_variance"};
  for (int d = 0; d < dim; ++d)
  {
    names.push_back("log_lengthscale_" + std::to_string(d));
  }
  return names;
}

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_KERNEL_UTILS_H
