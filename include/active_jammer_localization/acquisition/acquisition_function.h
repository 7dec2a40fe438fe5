// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H

#include <memory>
#include <string>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Acquisition map over the query rows (the cells of F, in F order): larger = more worth measuring.
 *
 * evaluate() gets the GP, the query rows and the posterior mean [dBm] / variance [dB^2] already computed
 * for them (the loop needs them anyway for the SME estimate), and returns one value per row, indexed
 * like the rows. Values are in dBm-like units; the planner normalises them (planning::normalizeAcquisition).
 */
class AcquisitionFunction
{
public:
  virtual ~AcquisitionFunction() = default;
  virtual std::string name() const = 0;

  /** @throw std::invalid_argument when mean/variance sizes differ from query.rows() */
  virtual Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                   const Eigen::VectorXd& mean, const Eigen::VectorXd& variance) = 0;

  /** @brief Convenience: predict, then evaluate(). */
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query);

protected:
  /** @throw std::invalid_argument naming name() when mean/variance sizes differ from query.rows() */
  void checkSizes(const Eigen::MatrixXd& query, const Eigen::VectorXd& mean, const Eigen::VectorXd& variance) const;
};

using AcquisitionFunctionPtr = std::unique_ptr<AcquisitionFunction>;

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H
