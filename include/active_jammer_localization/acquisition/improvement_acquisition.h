// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_ACQUISITION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_ACQUISITION_H

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief An acquisition over the improvement d = mu - y* on the incumbent y* = best reading + xi [dB] (the
 *        largest mean without readings), with sigma = sqrt(variance): ExpectedImprovement, ProbabilityOfImprovement.
 */
class ImprovementAcquisition : public AcquisitionFunction
{
public:
  using AcquisitionFunction::evaluate;
  /** @brief value(mu - y*, sigma) per row. @throw std::invalid_argument on size mismatch */
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;
  double xi() const { return xi_; }  //!< [dB]

protected:
  /** @throw std::invalid_argument naming `who` on a non-finite xi */
  ImprovementAcquisition(double xi_db, const char* who);
  /** @brief The acquisition value of one row from its improvement d [dB] and posterior std sigma [dB]. */
  virtual double value(double d, double sigma) const = 0;
  /** @brief True when sigma is negligible against d (the closed forms' sigma -> 0 limits apply). */
  static bool noSpread(double d, double sigma);
  /** @brief Standard normal CDF. */
  static double normalCdf(double z);

private:
  double xi_;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_IMPROVEMENT_ACQUISITION_H
