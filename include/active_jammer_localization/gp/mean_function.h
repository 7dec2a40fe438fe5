// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_MEAN_FUNCTION_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_MEAN_FUNCTION_H

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/target_scaling.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Prior mean of the GP, expressed in standardised target units.
 *
 * Parameters are in the mean's natural units (documented per class) with box bounds; the LML is
 * maximised over them jointly with the kernel's log parameters.
 */
class MeanFunction
{
public:
  virtual ~MeanFunction() = default;
  virtual std::unique_ptr<MeanFunction> clone() const = 0;
  virtual std::string name() const = 0;

  virtual int numParams() const = 0;
  virtual Eigen::VectorXd params() const = 0;
  /** @throw std::invalid_argument on wrong size or non-finite values */
  virtual void setParams(const Eigen::VectorXd& params) = 0;
  virtual Eigen::VectorXd lowerBounds() const = 0;
  virtual Eigen::VectorXd upperBounds() const = 0;
  virtual std::vector<std::string> paramNames() const = 0;

  /** @brief Mean of the standardised targets at every row of X. */
  virtual Eigen::VectorXd value(const Eigen::MatrixXd& X, const TargetScaling& scaling) const = 0;
  /** @brief d value / d params, rows(X) x numParams(). */
  virtual Eigen::MatrixXd gradient(const Eigen::MatrixXd& X, const TargetScaling& scaling) const = 0;

  /**
   * @brief Called by GpRegressor::fit() with the (clean) training data before any optimisation, so that
   *        data-dependent bounds and initial values can be set. Default: nothing.
   */
  virtual void adaptToData(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) { (void)X; (void)y; }

  /**
   * @brief Starting points for random restarts of the hyperparameter fit (count of them).
   *        Default: uniform inside the bounds.
   */
  virtual std::vector<Eigen::VectorXd> startPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int count,
                                                   std::mt19937& rng) const;
};

using MeanFunctionPtr = std::unique_ptr<MeanFunction>;

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_MEAN_FUNCTION_H
