// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/floor_readings.h"

namespace active_jammer_localization
{
namespace gp
{
bool isFloorReading(double y, std::optional<double> floor_dbm, const FloorNoiseParams& params)
{
  return floor_dbm && y <= *floor_dbm + params.band_db;
}

double floorNoiseScale(double y, std::optional<double> floor_dbm, const FloorNoiseParams& params)
{
  return isFloorReading(y, floor_dbm, params) ? params.noise_factor : 1.0;
}

Eigen::Array<bool, Eigen::Dynamic, 1> floorMask(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                                 const FloorNoiseParams& params)
{
  Eigen::Array<bool, Eigen::Dynamic, 1> mask(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i)
    mask(i) = isFloorReading(y(i), floor_dbm, params);
  return mask;
}

Eigen::VectorXd floorNoiseScale(const Eigen::VectorXd& y, std::optional<double> floor_dbm,
                                const FloorNoiseParams& params)
{
  Eigen::VectorXd w(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i)
    w(i) = floorNoiseScale(y(i), floor_dbm, params);
  return w;
}

}  // namespace gp
}  // namespace active_jammer_localization
