// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/truth_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "active_jammer_localization/world/raster_csv.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace localization
{
TruthField::TruthField(const world::WorldModel& world, double noise_variance_db2)
{
  const world::Scenario& s = world.scenario();
  if (s.field_path.empty())
    throw world::ScenarioError(s.directory + "/scenario.yaml: key 'field' is required for evaluation");
  if (!s.jammer)
    throw world::ScenarioError(s.directory + "/scenario.yaml: key 'jammer' is required for evaluation (metrics)");
  jammer_x_ = s.jammer->position[0];
  jammer_y_ = s.jammer->position[1];
  floor_ = s.measurement.floor_dbm;
  noise_variance_ = noise_variance_db2 > 0.0 ? noise_variance_db2 : s.measurement.noise_variance;

  const std::vector<double> raster = world::readRasterCsv(s.field_path, world.geometry(), "rss_dbm", true);
  const world::FeasibleSet& F = world.feasibleSet();
  values_.resize(F.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (double v : raster)
    if (std::isfinite(v))
      lowest = std::min(lowest, v);
  const double fill = floor_ ? *floor_ : lowest;
  if (!std::isfinite(fill))
    throw world::ScenarioError(s.field_path + ": no finite value in the field");
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    double v = raster[world.geometry().linear(F.cell(k))];
    if (!std::isfinite(v))
    {
      v = fill;
      ++nan_cells_;
    }
    values_[k] = v;
  }
  argmax_ = static_cast<int>(std::max_element(values_.begin(), values_.end()) - values_.begin());
}

double TruthField::sample(int k, std::mt19937& rng) const
{
  std::normal_distribution<double> noise(0.0, std::sqrt(noise_variance_));
  double f = values_.at(static_cast<std::size_t>(k));
  if (floor_)
    f = std::max(f, *floor_);
  return f + noise(rng);
}

}  // namespace localization
}  // namespace active_jammer_localization
