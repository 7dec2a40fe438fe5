// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_MEASUREMENT_SIMULATOR_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_MEASUREMENT_SIMULATOR_H

#include <cstdint>
#include <optional>
#include <random>

#include "active_jammer_localization/field/field_map.h"
#include "active_jammer_localization/world/reading.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace field
{
/** @brief How readings are simulated: y = max(f(x), floor) + N(0, noise_variance) (DESIGN.md). */
struct MeasurementParams
{
  /** @brief Variance of the additive Gaussian noise [dB^2]; default 2.5 (paper). Must be >= 0. */
  double noise_variance = 2.5;
  /** @brief Receiver floor [dBm]; absent = no floor. */
  std::optional<double> floor_dbm;

  /** @brief Copy noise variance and floor from a scenario's `measurement` block. */
  static MeasurementParams fromScenario(const world::MeasurementSpec& spec);
};

/**
 * @brief Noisy RSS readings from a FieldMap, reproducible from a seed: the package's one reading simulator (the
 *        field_simulator node and the evaluation).
 *
 * A reading is a world::Reading at the requested point (readCell: the cell centre) with
 * rss_dbm = max(f, floor) + N(0, noise_variance) and variance = noise_variance; one normal draw per reading
 * (none when the variance is 0). The simulator owns an std::mt19937 seeded in the constructor; the const overloads
 * taking an external generator let the evaluation give every method of a trial the same sequence of draws.
 * Off-map or inside-obstacle requests throw before any draw.
 */
class MeasurementSimulator
{
public:
  /**
   * @param[in] field true field (shared, must not be null)
   * @param[in] params noise variance and floor
   * @param[in] seed seed of the internal generator
   * @throw std::invalid_argument when field is null or empty, or noise_variance is negative or not finite
   */
  MeasurementSimulator(FieldMapConstPtr field, const MeasurementParams& params, std::uint32_t seed);

  /**
   * @brief Noise-free reading max(f(c), floor) at a free cell [dBm].
   * @throw std::out_of_range off the grid; std::invalid_argument inside an obstacle
   */
  double expected(const world::Cell& c) const;
  /**
   * @brief True when f(c) <= floor: a reading there is censored (the true power is at or below the floor).
   * @throw as expected()
   */
  bool atFloor(const world::Cell& c) const;

  /** @brief Noisy reading at the centre of a free cell, drawn from the internal generator. @throw as expected() */
  world::Reading readCell(const world::Cell& c);
  /** @brief Noisy reading at map-frame (x, y) [m] (the value of the cell holding it). @throw as expected() */
  world::Reading readAt(double x, double y);

  /** @brief Same as readCell() with an external generator. @throw as expected() */
  world::Reading readCell(const world::Cell& c, std::mt19937& rng) const;
  /** @brief Same as readAt() with an external generator. @throw as expected() */
  world::Reading readAt(double x, double y, std::mt19937& rng) const;

  const MeasurementParams& params() const { return params_; }
  const FieldMap& field() const { return *field_; }

private:
  world::Reading make(double x, double y, const world::Cell& c, std::mt19937& rng) const;

  FieldMapConstPtr field_;
  MeasurementParams params_;
  std::mt19937 rng_;
};

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_MEASUREMENT_SIMULATOR_H
