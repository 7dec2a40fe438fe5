// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_SOURCE_SCAN_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_SOURCE_SCAN_H

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/localization/estimate.h"
#include "active_jammer_localization/localization/peak_finder.h"
#include "active_jammer_localization/world/feasible_set.h"
#include "active_jammer_localization/world/grid_geometry.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief A log-distance envelope of one source: power_dbm - 10 exponent log10(max(d, r0) / r0) at distance d. */
struct SourceEnvelope
{
  double x = 0.0, y = 0.0;  //!< the source (an estimate's best reading) [m]
  double power_dbm = 0.0;   //!< at the reference distance r0 [dBm]
  double exponent = 2.0;    //!< path-loss exponent
};

/** @brief Where one more source would explain the readings best. */
struct SourceCandidate
{
  int cell = -1;                                                //!< F index; -1 = none
  double gain_db2 = 0.0;                                        //!< drop of the residual sum of squares [dB^2]
  double power_dbm = std::numeric_limits<double>::quiet_NaN();  //!< its fitted power at r0 [dBm]
};

/**
 * @brief Where a jammer only its shoulder shows could be (docs/LOCALIZATION.md, "Searching for further jammers",
 *        item 5).
 *
 * The GP smooths a jammer's sharp peak, so a second jammer close to a first one stays below the list's lobe test
 * until a reading lands within a few metres of it. Its shoulder shows in the readings: they stand above what the
 * found jammers explain. The scan fits each finished estimate's envelope (a log-distance line through the readings
 * within kFitRadius of it, NLOS readings more than kNlosDrop below the line left out, refitted), takes each
 * reading's excess over the sum of the envelopes (in mW, with the floor), and finds the cell where one more
 * free-space source, strong enough to pass the list's tests there, lowers the sum of the squared excesses most.
 */
class SourceScan
{
public:
  /**
   * @param[in] F, geometry the world's feasible set and grid (must outlive the scan)
   * @param[in] peaks the list's peak finder (lobe test, floor, reference distance; must outlive the scan)
   * @param[in] floor_dbm the receiver floor; absent = none
   */
  SourceScan(const world::FeasibleSet& F, const world::GridGeometry& geometry, const PeakFinder& peaks,
             std::optional<double> floor_dbm);

  /** @brief The envelope of the source at (x, y) with best reading peak_dbm from the readings (free space through
   *         that reading when fewer than three readings are usable). */
  SourceEnvelope fitEnvelope(double x, double y, double peak_dbm, const std::vector<PeakReading>& readings) const;

  /**
   * @brief The best cell for one more source.
   * @param[in] readings the usable readings (non-finite values are skipped)
   * @param[in] found the finished estimates (at least one; else no candidate)
   * @param[in] test_level per F cell, the level a source there must pass (PeakFinder::testLevel of found; cells
   *            with a non-finite level are not proposed)
   * @param[in] candidate which F cells may be proposed (e.g. unread ones)
   * @throws std::invalid_argument when test_level does not hold one value per F cell
   */
  SourceCandidate best(const std::vector<PeakReading>& readings, const std::vector<const JammerEstimate*>& found,
                       const Eigen::VectorXd& test_level, const std::function<bool(int)>& candidate) const;

private:
  double envelopeAt(const SourceEnvelope& e, double x, double y) const;

  const world::FeasibleSet& F_;
  const world::GridGeometry& g_;
  const PeakFinder& peaks_;
  std::optional<double> floor_;
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_SOURCE_SCAN_H
