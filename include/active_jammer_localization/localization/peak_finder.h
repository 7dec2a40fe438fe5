// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_PEAK_FINDER_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_PEAK_FINDER_H

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/localization/estimate.h"
#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace localization
{
/**
 * @brief Settings of the jammer list (PeakFinder; docs/LOCALIZATION.md, "Several jammers"). They only read the
 *        model: what is sampled does not depend on them.
 */
struct PeakParams
{
  int max_jammers = 4;  //!< most estimates reported, >= 1 [4]
  /** @brief A posterior-mean peak is a separate candidate when it rises this far above the saddle that joins it to
   *         a higher peak (its prominence) [dB]; smaller bumps belong to the higher peak's basin [3] */
  double peak_prominence_db = 3.0;
  /** @brief A peak is a jammer only when its best reading lies this far above the scenario's floor [dB]; no floor
   *         (measurement.floor_dbm absent): no such test [10] */
  double peak_floor_margin_db = 10.0;
  /** @brief Lobe test: a weaker peak is a multipath lobe of a stronger estimate when its best reading is at most
   *         lobe_margin_db above the free-space envelope y_s - 20 log10(max(d, lobe_ref_distance_m) /
   *         lobe_ref_distance_m) of the stronger one (best reading y_s, distance d between the best readings)
   *         [m] [2] */
  double lobe_ref_distance_m = 2.0;
  double lobe_margin_db = 20.0;  //!< [dB] [20]
};

/** @brief A reading as the peak finder sees it: its grid cell and value (gated outliers left out by the caller). */
struct PeakReading
{
  world::Cell cell;
  double rss_dbm = 0.0;
};

/** @brief A credible region: the cells that can still be the maximiser at confidence beta. */
struct CredibleRegion
{
  std::vector<int> cells;  //!< F indices
  double radius_m = std::numeric_limits<double>::quiet_NaN();      //!< max distance centre -> region cell [m]
  double max_sigma_db = std::numeric_limits<double>::quiet_NaN();  //!< largest sigma in the region [dB]
};

/**
 * @brief Credible region {k : mu_k + beta sigma_k >= max_j (mu_j - beta sigma_j)} over F, or over the F cells with
 *        basin[k] == label when basin is given; radius around (centre_x, centre_y). Empty (NaN radius) without
 *        variance (variance.size() != mean.size()).
 */
CredibleRegion credibleRegion(const world::FeasibleSet& F, const world::GridGeometry& g, const Eigen::VectorXd& mean,
                              const Eigen::VectorXd& variance, double beta, double centre_x, double centre_y,
                              const std::vector<int>* basin = nullptr, int label = -1);

/**
 * @brief The jammers a posterior mean over F and the readings show (docs/LOCALIZATION.md, "Several jammers").
 *
 * 1. Peaks of the mean over F (8-neighbours, no corner cutting) by flooding from the top: a peak's prominence is
 *    its height over the highest saddle that joins it to a higher peak; a peak with prominence >= peak_prominence_db
 *    (and the global maximum) is a candidate, every F cell belongs to the basin of one candidate.
 * 2. The first estimate is the best reading so far (BOE) with the peak of its basin (SME) and that basin's region:
 *    the paper's single estimate (mean argmax, global region) when the reading lies in the global maximum's basin.
 *    When that reading is below floor + peak_floor_margin_db, every reading is at the floor: no estimate at all.
 * 3. Every other candidate, strongest best reading first: its best reading (in its basin) must be above floor +
 *    margin and above every stronger estimate's free-space envelope + lobe_margin_db (else it is a lobe of it), up to
 *    max_jammers estimates.
 */
class PeakFinder
{
public:
  /** @brief Candidate peaks of a mean over F. */
  struct Peaks
  {
    std::vector<int> peak;              //!< F index of each candidate; peak[0] is the global maximum (meanArgmax)
    std::vector<double> prominence_db;  //!< per candidate [dB] (the global maximum: over the lowest cell of F)
    std::vector<double> saddle_dbm;     //!< mean at the candidate's saddle [dBm]
    std::vector<int> basin;             //!< per F cell: the candidate (index into peak) it belongs to, -1 none
  };

  /**
   * @param[in] F, geometry the world's feasible set and grid (must outlive the finder)
   * @param[in] params settings (validated)
   * @param[in] floor_dbm the receiver floor [dBm]; absent = no floor test
   * @throw std::invalid_argument on invalid params
   */
  PeakFinder(const world::FeasibleSet& F, const world::GridGeometry& geometry, const PeakParams& params,
             std::optional<double> floor_dbm);

  /** @brief Check ranges. @throw std::invalid_argument naming the field */
  static void validate(const PeakParams& params);

  /** @brief Candidate peaks and basins of mean (|F| values; non-finite cells belong to no basin). Empty when mean
   *         has no finite value. */
  Peaks peaks(const Eigen::VectorXd& mean) const;

  /**
   * @brief The estimates, strongest first after the first one (at most max_jammers; none when every reading is at
   *        the floor, or without a reading or a mean).
   * @param[in] mean, variance posterior over F [dBm], [dB^2] (variance may be empty: no region, no confidence)
   * @param[in] readings every usable reading, in arrival order (the first of equal best readings is the BOE)
   * @param[in] region_beta beta of the credible regions
   */
  std::vector<JammerEstimate> find(const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                                   const std::vector<PeakReading>& readings, double region_beta) const;

  const PeakParams& params() const { return params_; }
  /** @brief floor + peak_floor_margin_db: a jammer's best reading lies above it (-inf without a floor). */
  double floorLevel() const;
  /** @brief The lobe test's level at (x, y): the free-space envelope of the stronger estimate s plus lobe_margin_db;
   *         a peak read there at or below it is a lobe of s. */
  double lobeLevel(const JammerEstimate& s, double x, double y) const;
  /** @brief The level a new peak at (x, y) must pass to be reported beside the estimates found: the floor test and
   *         each one's lobe test (their maximum; floorLevel() when found is empty). */
  double testLevel(const std::vector<const JammerEstimate*>& found, double x, double y) const;

private:
  Estimate cellEstimate(const world::Cell& c) const;

  const world::FeasibleSet& F_;
  const world::GridGeometry& g_;
  PeakParams params_;
  std::optional<double> floor_;
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_PEAK_FINDER_H
