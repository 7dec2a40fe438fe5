// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_UCB_ACQUISITION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_UCB_ACQUISITION_H

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/** @brief UCB a = mu + kappa sigma [dBm] (the paper, kappa = 2). */
class UcbAcquisition : public AcquisitionFunction
{
public:
  /** @throw std::invalid_argument on kappa < 0 or non-finite */
  explicit UcbAcquisition(double kappa = 2.0);
  std::string name() const override { return "ucb"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;
  double kappa() const { return kappa_; }

private:
  double kappa_;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_UCB_ACQUISITION_H
