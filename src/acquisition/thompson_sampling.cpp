// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/thompson_sampling.h"

#include <stdexcept>

namespace active_jammer_localization
{
namespace acquisition
{
ThompsonSampling::ThompsonSampling(unsigned int seed, int num_features) : rng_(seed), num_features_(num_features)
{
  if (num_features < 1)
  {
    throw std::invalid_argument("ThompsonSampling: num_features must be >= 1");
  }
}

Eigen::VectorXd ThompsonSampling::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                           const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance);
  return gp.samplePosterior(query, rng_, num_features_);
}

}  // namespace acquisition
}  // namespace active_jammer_localization
