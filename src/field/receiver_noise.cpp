// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/receiver_noise.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace field
{
NoiseModel noiseModelFromString(const std::string& name)
{
  if (name == "iid")
    return NoiseModel::kIid;
  if (name == "ar1")
    return NoiseModel::kAr1;
  throw std::invalid_argument("unknown noise model '" + name + "' (known: iid, ar1)");
}

const char* noiseModelName(NoiseModel model)
{
  return model == NoiseModel::kAr1 ? "ar1" : "iid";
}

ReceiverNoise::ReceiverNoise(const ReceiverNoiseParams& params, std::mt19937 noise_rng, std::mt19937 outlier_rng)
  : params_(params), rng_(noise_rng), outlier_rng_(outlier_rng)
{
  if (!(params.sigma_db >= 0.0) || !std::isfinite(params.sigma_db) || !(std::abs(params.rho) < 1.0) ||
      !(params.offset_sd_db >= 0.0) || !std::isfinite(params.offset_sd_db) || !(params.outlier_rate >= 0.0) ||
      !(params.outlier_rate <= 1.0))
  {
    throw std::invalid_argument("ReceiverNoise: need sigma >= 0, |rho| < 1, offset sd >= 0, outlier rate in [0, 1]");
  }
  if (params_.model == NoiseModel::kAr1)
    offset_ = params_.offset_sd_db * normal_(rng_);
}

double ReceiverNoise::next()
{
  const double eps = normal_(rng_);
  if (params_.model == NoiseModel::kIid)
    return params_.sigma_db * eps;
  state_ = started_ ? params_.rho * state_ + std::sqrt(1.0 - params_.rho * params_.rho) * params_.sigma_db * eps
                    : params_.sigma_db * eps;
  started_ = true;
  return offset_ + state_;
}

double ReceiverNoise::read(double expected_dbm)
{
  return outlier(expected_dbm + next());
}

double ReceiverNoise::outlier(double y)
{
  if (params_.outlier_rate <= 0.0)
    return y;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double draw = u(outlier_rng_);
  if (draw >= params_.outlier_rate)
    return y;
  ++outliers_;
  return draw < 0.5 * params_.outlier_rate ? y + 60.0 : -200.0;
}

}  // namespace field
}  // namespace active_jammer_localization
