// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/floor_readings.h"

namespace active_jammer_localization
{
namespace gp
{
Eigen::Array<bool, Eigen::Dynamic, 1> floorMask(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                                 const FloorNoiseParams& params)
{
  Eigen::Array<bool, Eigen::Dynamic, 1> mask = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(y.size(), false);
  if (floor_dbm)
  {
    mask = y.array() <= *floor_dbm + params.band_db;
  }
  return mask;
}

Eigen::VectorXd floorNoiseScale(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                const FloorNoiseParams& params)
{
  const auto mask = floorMask(y, floor_dbm, params);
  return mask.select(Eigen::VectorXd::Constant(y.size(), params.noise_factor), Eigen::VectorXd::Ones(y.size()));
}

}  // namespace gp
}  // namespace active_jammer_localization
