// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_THOMPSON_SAMPLING_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_THOMPSON_SAMPLING_H

#include <random>

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Thompson sampling: one joint posterior sample over the rows [dBm] (GpRegressor::samplePosterior, random
 *        Fourier features + pathwise update), from a generator seeded at construction; each call draws anew.
 */
class ThompsonSampling : public AcquisitionFunction
{
public:
  /** @throw std::invalid_argument on num_features < 1 */
  explicit ThompsonSampling(unsigned int seed = 1, int num_features = 1024);
  std::string name() const override { return "thompson"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  std::mt19937 rng_;
  int num_features_;
};

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_THOMPSON_SAMPLING_H
