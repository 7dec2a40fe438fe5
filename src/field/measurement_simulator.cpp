// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/field/measurement_simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace active_jammer_localization
{
namespace field
{
MeasurementParams MeasurementParams::fromScenario(const world::MeasurementSpec& spec)
{
  MeasurementParams p;
  p.noise_variance = spec.noise_variance;
  p.floor_dbm = spec.floor_dbm;
  return p;
}

MeasurementSimulator::MeasurementSimulator(FieldMapConstPtr field, const MeasurementParams& params,
                                           std::uint32_t seed)
  : field_(std::move(field)), params_(params), rng_(seed)
{
  if (!field_ || field_->empty())
    throw std::invalid_argument("MeasurementSimulator: field is null or empty");
  if (!std::isfinite(params_.noise_variance) || params_.noise_variance < 0.0)
    throw std::invalid_argument("MeasurementSimulator: noise_variance must be finite and >= 0");
  if (params_.floor_dbm && !std::isfinite(*params_.floor_dbm))
    throw std::invalid_argument("MeasurementSimulator: floor_dbm must be finite");
}

double MeasurementSimulator::expected(const world::Cell& c) const
{
  const double f = field_->rss(c);  // throws off-map / inside obstacles
  return params_.floor_dbm ? std::max(f, *params_.floor_dbm) : f;
}

bool MeasurementSimulator::atFloor(const world::Cell& c) const
{
  const double f = field_->rss(c);  // throws off-map / inside obstacles
  return params_.floor_dbm && f <= *params_.floor_dbm;
}

world::Reading MeasurementSimulator::make(double x, double y, const world::Cell& c, std::mt19937& rng) const
{
  world::Reading r;
  r.x = x;
  r.y = y;
  r.variance = params_.noise_variance;
  // y = max(f, floor) + N(0, sigma^2) (DESIGN.md, paper Sec. 2); the floor is applied before the noise. A fresh
  // distribution per reading, so its noise depends only on the generator, not on a value cached by an earlier one.
  std::normal_distribution<double> noise(0.0, std::sqrt(params_.noise_variance));
  r.rss_dbm = expected(c) + (params_.noise_variance > 0.0 ? noise(rng) : 0.0);
  return r;
}

world::Reading MeasurementSimulator::readCell(const world::Cell& c)
{
  return readCell(c, rng_);
}

world::Reading MeasurementSimulator::readAt(double x, double y)
{
  return readAt(x, y, rng_);
}

world::Reading MeasurementSimulator::readCell(const world::Cell& c, std::mt19937& rng) const
{
  const world::GridGeometry& g = field_->geometry();
  field_->rss(c);  // validate before touching the generator
  return make(g.centerX(c.i), g.centerY(c.j), c, rng);
}

world::Reading MeasurementSimulator::readAt(double x, double y, std::mt19937& rng) const
{
  field_->rssAt(x, y);  // validate (off-map, non-finite, obstacle) before touching the generator
  return make(x, y, field_->geometry().cellAt(x, y), rng);
}

}  // namespace field
}  // namespace active_jammer_localization
