// SPDX-License-Identifier: BSD-3-Clause
// Shared by the acquisition tests: a GP fitted to a cone peaking at (0.3, 0.7) and a 20 x 20 query grid.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_ACQUISITION_ACQUISITION_TEST_UTILS_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_ACQUISITION_ACQUISITION_TEST_UTILS_H

#include <memory>
#include <random>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/se_ard_kernel.h"

namespace ajl_acquisition_test
{
namespace gp = active_jammer_localization::gp;

/** @brief A GP on 20 seeded readings of -60 - 20 |p - (0.3, 0.7)| [dBm]; query = 400 grid rows (z = 0). */
inline gp::GpRegressor fittedGp(Eigen::MatrixXd& query)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd X(20, 3);
  Eigen::VectorXd y(20);
  for (int i = 0; i < 20; ++i)
  {
    X.row(i) << u(rng), u(rng), 0.0;
    y(i) = -60.0 - 20.0 * (X.row(i).head<2>() - Eigen::RowVector2d(0.3, 0.7)).norm();
  }
  gp::GpRegressor model(std::make_unique<gp::SeArdKernel>(3, 1.0, 0.3));
  model.fit(X, y);
  query.resize(400, 3);
  for (int i = 0; i < 400; ++i)
  {
    query.row(i) << (i % 20 + 0.5) / 20.0, (i / 20 + 0.5) / 20.0, 0.0;
  }
  return model;
}

}  // namespace ajl_acquisition_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_ACQUISITION_ACQUISITION_TEST_UTILS_H
