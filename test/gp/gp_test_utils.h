// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the gp tests: finite-difference gradients, synthetic data, the scikit-learn reference file.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_GP_GP_TEST_UTILS_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_GP_GP_TEST_UTILS_H

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace ajl_gp_test
{
namespace gp = active_jammer_localization::gp;

/** @brief Central finite differences of gp.lmlAndGradient's value. */
inline Eigen::VectorXd fdGradient(gp::GpRegressor& model, const Eigen::VectorXd& h, double step = 1e-5)
{
  Eigen::VectorXd g(h.size());
  for (Eigen::Index i = 0; i < h.size(); ++i)
  {
    Eigen::VectorXd a = h, b = h;
    const double s = step * std::max(1.0, std::abs(h(i)));
    a(i) += s;
    b(i) -= s;
    g(i) = (model.lmlAndGradient(a, nullptr) - model.lmlAndGradient(b, nullptr)) / (2.0 * s);
  }
  return g;
}

/** @brief Every component within rel_tol of the finite difference (floor: 1e-3 of the gradient's norm). */
inline void expectGradientMatches(const Eigen::VectorXd& analytic, const Eigen::VectorXd& fd, double rel_tol = 1e-5)
{
  ASSERT_EQ(analytic.size(), fd.size());
  const double floor_value = 1e-3 * std::max(1.0, fd.norm());
  for (Eigen::Index i = 0; i < fd.size(); ++i)
  {
    EXPECT_LE(std::abs(analytic(i) - fd(i)), rel_tol * std::max(std::abs(fd(i)), floor_value))
        << "component " << i << ": analytic " << analytic(i) << " vs finite difference " << fd(i);
  }
}

/** @brief n random feature rows in [0,1]^d. */
inline Eigen::MatrixXd randomRows(int n, int d, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd X(n, d);
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < d; ++k)
    {
      X(i, k) = u(rng);
    }
  }
  return X;
}

/** @brief rows x cols entries uniform in [-1, 1] (a seeded Eigen::MatrixXd::Random, which uses rand()). */
inline Eigen::MatrixXd uniformMatrix(int rows, int cols, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
  {
    for (int i = 0; i < rows; ++i)
    {
      M(i, j) = u(rng);
    }
  }
  return M;
}

/** @brief A smooth test field in dBm. */
inline Eigen::VectorXd smoothField(const Eigen::MatrixXd& X)
{
  Eigen::VectorXd y(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i)
  {
    y(i) = -70.0 + 8.0 * std::sin(4.0 * X(i, 0)) * std::cos(3.0 * X(i, 1)) + 2.0 * X(i, 2);
  }
  return y;
}

/** @brief The file written by scripts/make_gp_reference.py. */
struct SklearnReference
{
  struct Entry
  {
    Eigen::VectorXd theta, grad, optimum_theta;
    double lml = 0.0, optimum_lml = 0.0;
  };
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  std::map<std::string, Entry> kernels;

  static SklearnReference load(const std::string& path)
  {
    std::ifstream in(path);
    if (!in)
    {
      throw std::runtime_error("cannot open " + path);
    }
    SklearnReference ref;
    std::string key, current;
    auto readVec = [&in](int n) {
      Eigen::VectorXd v(n);
      for (int i = 0; i < n; ++i)
      {
        in >> v(i);
      }
      return v;
    };
    while (in >> key)
    {
      if (key[0] == '#')
      {
        std::string rest;
        std::getline(in, rest);
      }
      else if (key == "X")
      {
        int n, d;
        in >> n >> d;
        ref.X.resize(n, d);
        for (int i = 0; i < n; ++i)
        {
          for (int k = 0; k < d; ++k)
          {
            in >> ref.X(i, k);
          }
        }
      }
      else if (key == "y")
      {
        int n;
        in >> n;
        ref.y = readVec(n);
      }
      else if (key == "kernel")
      {
        in >> current;
      }
      else if (key == "theta" || key == "grad" || key == "optimum_theta")
      {
        int n;
        in >> n;
        Eigen::VectorXd v = readVec(n);
        auto& e = ref.kernels[current];
        (key == "theta" ? e.theta : key == "grad" ? e.grad : e.optimum_theta) = v;
      }
      else if (key == "lml")
      {
        in >> ref.kernels[current].lml;
      }
      else if (key == "optimum_lml")
      {
        in >> ref.kernels[current].optimum_lml;
      }
      else
      {
        throw std::runtime_error("unexpected key '" + key + "' in " + path);
      }
    }
    return ref;
  }
};

}  // namespace ajl_gp_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_GP_GP_TEST_UTILS_H
