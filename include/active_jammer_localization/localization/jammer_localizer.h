// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_JAMMER_LOCALIZER_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_JAMMER_LOCALIZER_H

#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/acquisition/acquisition_function.h"
#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/surrogate.h"
#include "active_jammer_localization/localization/estimate.h"
#include "active_jammer_localization/localization/localizer_params.h"
#include "active_jammer_localization/localization/peak_finder.h"
#include "active_jammer_localization/localization/source_scan.h"
#include "active_jammer_localization/planning/sampling_strategy.h"
#include "active_jammer_localization/world/reading.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief What addReading() did with a reading. */
enum class ReadingStatus
{
  kAccepted,
  kRejectedNonFinite,  //!< NaN/inf position, value or variance, a variance <= 0, or |value| > kMaxAbsDbm
  kRejectedOffMap      //!< position outside the grid
};

using world::kMaxAbsDbm;

/** @brief Counters of addReading() outcomes. Readings inside the grid but outside F are accepted and counted. */
struct ReadingCounters
{
  long accepted = 0;
  long rejected_nonfinite = 0;
  long rejected_off_map = 0;
  long outside_feasible = 0;  //!< accepted readings whose cell is not in F (obstacle/courtyard)
  long gated = 0;             //!< readings update() down-weighted as outliers (LocalizerParams::outlier_gate)
};

/** @brief The loop's estimates and credible region after the last update(). */
struct Estimates
{
  Estimate boe;       //!< best observed: the cell of the highest reading so far (D0 included; gated outliers not)
  Estimate sme;       //!< surrogate: argmax of the GP mean over F
  Estimate theta;     //!< physics mean's source position (LogDistance mean only)
  /** @brief F indices of the credible region {mu + beta sigma >= max(mu - beta sigma)}; empty without variance. */
  std::vector<int> region;
  double region_radius_m = std::numeric_limits<double>::quiet_NaN();  //!< max distance SME -> region cell [m]
  double max_sigma_region_db = std::numeric_limits<double>::quiet_NaN();  //!< largest sigma in the region [dB]
  bool stop = false;  //!< the stop rule holds (LocalizerParams::stop_*)
  /** @brief Every jammer the model shows, 0..max_jammers (PeakFinder): none when every reading is at the floor;
   *         else the first has the boe above (its sme and region are those of the best reading's basin: the ones
   *         above when that basin holds the mean's argmax), then the others, strongest first. */
  std::vector<JammerEstimate> jammers;
};

/** @brief Wall time of the stages of the last update() and plan() [ms]. */
struct StageTimes
{
  double refit_ms = 0.0;      //!< hyperparameter optimisation (incl. the regressor's conditioning)
  double posterior_ms = 0.0;  //!< posterior over F (rebuild or rank-b update) + estimates
  double acquisition_ms = 0.0;
  double plan_ms = 0.0;
};

/** @brief Outcome of one acquire(): where the exploitation steps want the next plan to go. */
struct AcquireResult
{
  /** @brief Target chosen by the exploitation or the local exploitation step; absent = the strategy's own target
   *         (the acquisition argmax for A-UCB*). */
  std::optional<world::Cell> target;
  bool exploit = false;  //!< the exploitation step chose the target
  bool local = false;    //!< the local exploitation step chose the target
  /** @brief The search for further jammers (LocalizerParams::search_jammers) set the acquisition map (the
   *         unexplained UCB) or the target (the local step at a newer, unfinished estimate). */
  bool search = false;
};

/** @brief Outcome of one plan() (or step()). */
struct StepResult
{
  planning::PlanStatus status = planning::PlanStatus::kOk;
  std::string message;
  world::Cell target;                       //!< planned-to cell (aucb), or the agent cell (rm/ris)
  std::vector<world::Cell> path;            //!< cells walked, old agent cell first
  std::vector<world::Cell> waypoints;       //!< b_n measurement cells, in order
  double length_m = 0.0;                    //!< walked this step [m]
  bool exploit = false;                     //!< the exploitation step chose the target
  bool local = false;                       //!< the local exploitation step chose the target
  bool search = false;                      //!< the search for further jammers chose the map or target
};

/**
 * @brief The BO loop of DESIGN.md over one world: readings D, agent cell, GP surrogate, acquisition over F, and a
 *        sampling strategy (A-UCB*, A-UCB* delta = inf, RM, RIS).
 *
 * Use: addReading() for D0 and for every new reading, update() to ingest all of them into the surrogate
 * (gp::BoundedGpSurrogate: the exact GP up to LocalizerParams::exact_max_readings readings, then readings merged
 * per cell with at most inducing_max rows; refits as the gp::RefitPolicy of LocalizerParams decides, rank-b
 * posterior updates in between), estimates(), then plan() for the next path and waypoints (the agent moves to the
 * path's end).
 * step() = update() + plan(); plan() = acquire() + the strategy. A node that plans elsewhere (gp_mapper) calls
 * acquire() alone after each update(). Not thread-safe; one instance per trial. The world must outlive the localizer.
 */
class JammerLocalizer
{
public:
  /**
   * @param[in] world the scenario's world (F, features, geometry; the floor from its measurement spec)
   * @param[in] params settings (validated)
   * @param[in] start agent start cell; snapped to the nearest F cell when not in F
   * @throw std::invalid_argument on invalid params
   */
  JammerLocalizer(const world::WorldModel& world, const LocalizerParams& params, const world::Cell& start);

  /** @brief Queue a reading for the next update(); rejected readings are counted, never silently dropped.
   *  A reported variance above the nominal noise scales this reading's GP noise (variance / nominal); smaller values
   *  count as nominal, NaN = not reported. */
  ReadingStatus addReading(const world::Reading& reading);
  const ReadingCounters& readingCounters() const { return counters_; }

  /** @brief Ingest the queued readings into the surrogate and recompute the estimates. @return false when nothing
   *         was queued (no change). Fit failures keep the previous hyperparameters (counted in fitFailures()). */
  bool update();
  /**
   * @brief Acquisition map over F (acquisitionMap()) and the exploitation / local exploitation target, no path; the
   *        agent does not move. Call it once per update: the local step's patience counts its calls. Strategies
   *        without an acquisition (rm, ris) get an empty result and no map.
   * @throw std::invalid_argument (strategies with an acquisition) when no reading was ingested yet: update()
   *        returned false so far, e.g. every reading was rejected; plan() and step() likewise
   */
  AcquireResult acquire(int robot = 0);
  /** @brief acquire(), then the strategy's path and waypoints to its target; moves the robot to the path end. */
  StepResult plan(int robot = 0);
  /** @brief update() then plan() (robot 0). */
  StepResult step();

  /** @brief A further robot of a team sharing this model (robot 0 is the constructor's); snapped like the start.
   *  @return its index for acquire(), plan(), commit(), agentCell() */
  int addRobot(const world::Cell& start);
  int robots() const { return static_cast<int>(robots_.size()); }
  /**
   * @brief Coordination of a team (docs/LOCALIZATION.md "Teams"): a robot has committed to `target` and will read at
   *        `reading_cells`. Until the next update() that ingests readings (or clearCommitments()), acquire() of
   *        every robot plans on the variance after hallucinated readings at up to LocalizerParams::team_hallucinations
   *        of those cells (GP-BUCB: values = the posterior mean, so the mean is unchanged), and never targets a
   *        committed target. Cells off F are skipped; a robot that commits nothing leaves the others unaware of it.
   */
  void commit(const world::Cell& target, const std::vector<world::Cell>& reading_cells);
  void clearCommitments();
  /** @brief F indices of the targets committed since the last update() that ingested readings. */
  const std::vector<int>& committedTargets() const { return committed_targets_; }

  const Estimates& estimates() const { return estimates_; }
  const StageTimes& stageTimes() const { return times_; }
  /** @throw std::out_of_range for a robot index outside [0, robots()) (also acquire(), plan(), setAgentCell()) */
  world::Cell agentCell(int robot = 0) const;
  /** @brief Where the robot is now (a ROS wrapper that plans elsewhere tells the core); snapped to the nearest F
   *         cell when not in F. The local exploitation step and the strategy plan from here. */
  void setAgentCell(const world::Cell& cell, int robot = 0);
  int agentIndex(int robot = 0) const { return robotAt(robot).agent; }
  /** @brief Posterior mean over F [dBm] and variance [dB^2] (variance empty for rm/ris, which do not need it; both
   *         empty before the first update()). */
  const Eigen::VectorXd& posteriorMean() const { return surrogate_->mean(); }
  const Eigen::VectorXd& posteriorVariance() const { return surrogate_->variance(); }
  /** @brief Last acquisition map over F (empty before the first acquire() or for rm/ris). */
  const Eigen::VectorXd& acquisitionMap() const { return acquisition_map_; }
  const gp::GpRegressor& model() const { return surrogate_->model(); }
  /** @brief The surrogate of the field over F (refit policy and its counters included). */
  const gp::Surrogate& surrogate() const { return *surrogate_; }
  const LocalizerParams& params() const { return params_; }
  const world::WorldModel& world() const { return world_; }
  int updates() const { return updates_; }
  int refits() const { return surrogate_->refitPolicy().refits(); }
  /** @brief Refits that failed (the previous hyperparameters stayed). */
  int fitFailures() const { return surrogate_->refitPolicy().failures(); }
  /** @brief Readings in the model (every accepted reading after update(); readingCounters().accepted counts them
   *         at addReading()). */
  long readings() const { return static_cast<long>(y_all_.size()); }
  /** @brief Readings accepted but not yet in the model (queued for the next update()). */
  long pending() const { return static_cast<long>(pending_.size()); }
  /** @brief The model's sizes: regime (exact / merged), readings, merged cells, GP rows, centre (inducing) cells,
   *         rows of the last refit's LML, posterior rebuilds. */
  gp::SurrogateStats modelStats() const { return surrogate_->stats(); }

private:
  struct Pending
  {
    Eigen::RowVector3d features;
    double y;
    double scale;
    world::Cell cell;
    bool gated = false;
  };

  /** @brief One robot of the team: its cell and its local-step patience. */
  struct Robot
  {
    int agent = 0;  // F index of its cell
    // Local exploitation patience: consecutive local steps without a new best reading.
    int local_failures = 0;
    bool last_plan_local = false;
    double last_plan_best_y = -std::numeric_limits<double>::infinity();
    // F index of the target of the last plan on the unexplained UCB (searchFurther), -1 none; whether the mean
    // itself came within search_evidence_db of the tests there (a bump the readings show).
    int search_target = -1;
    bool search_target_evidence = false;
    // Search evidence patience: consecutive plans on such targets without a new best reading or estimate.
    int evidence_plans = 0;
    std::size_t last_plan_jammers = 0;
  };
  const Robot& robotAt(int robot) const;
  /** @brief F index of the robot of the running acquire() / plan(). */
  int agent() const { return robots_[active_].agent; }
  /** @brief The variance acquire() plans on: the posterior's, or after the team's hallucinated readings. */
  const Eigen::VectorXd& planningVariance() const;
  bool isCommittedTarget(int k) const;

  /** @brief The outlier gate over the pending readings (LocalizerParams::outlier_gate). */
  void gateOutliers();

  /** @brief The unfitted regressor (two-scale kernel, the configured mean) every cold refit starts from. */
  gp::GpRegressor makeRegressor() const;
  void computeEstimates();
  /** @brief F index of the local exploitation target around a peak (LocalizerParams::local_every), -1 if none
   *         qualifies: the highest-acquisition cell of unmeasuredAbove(peak, level) within one budget of the agent.
   *  @param[in] level the best reading of that peak [dBm] */
  int localTarget(const Estimate& peak, double level) const;
  /** @brief Unmeasured F cells (not the agent's) within local_radius_m of peak whose UCB mean + kappa sigma still
   *         exceeds level [dBm]: where a reading can still beat the peak's best one. */
  std::vector<int> unmeasuredAbove(const Estimate& peak, double level) const;
  /** @brief Every reading but the gated outliers, in arrival order (what the list and the scan read). */
  std::vector<PeakReading> usableReadings() const;
  /** @brief A jammer estimate whose peak is measured out: its best reading lies within exploit_radius_m of its
   *         mean's peak and unmeasuredAbove() is empty around it. */
  bool peakFinished(const JammerEstimate& e) const;
  /** @brief F index k (may be -1) is a cell a robot can still be sent to read: in F, not the active robot's cell,
   *         no reading yet, not a committed target. */
  bool unreadCandidate(int k) const;
  /** @brief The highest-mean F cell of the 8-neighbourhood of `c` without a reading (not the agent's, not
   *         committed), -1 if none. */
  int unreadNeighbour(const world::Cell& c) const;
  /** @brief The search for further jammers (LocalizerParams::search_jammers; docs/LOCALIZATION.md): once the first
   *         estimate is finished, refine a newer unfinished one, else replace the acquisition map by the
   *         unexplained UCB (and keep the robot's last target on it while that is unread and unexplained).
   *         @return false when it has nothing to do (the usual steps apply). */
  bool searchFurther(AcquireResult& out);
  Estimate cellEstimate(const world::Cell& c) const;

  const world::WorldModel& world_;
  LocalizerParams params_;
  Eigen::MatrixXd features_;  // |F| x 3
  std::optional<double> floor_;
  double nominal_noise_ = 2.5;
  PeakFinder peak_finder_;
  SourceScan source_scan_;

  std::mt19937 strategy_rng_;
  acquisition::AcquisitionFunctionPtr acquisition_;
  planning::SamplingStrategyPtr strategy_;
  gp::SurrogatePtr surrogate_;

  std::vector<Pending> pending_;
  std::vector<double> y_all_;
  std::vector<world::Cell> cell_all_;
  std::vector<bool> gated_all_;  // per reading: gated as an outlier (no BOE, no jammer estimate)
  std::vector<int> visits_;  // readings per F cell
  int best_reading_ = -1;

  std::vector<Robot> robots_;
  int active_ = 0;
  std::vector<int> committed_targets_;  // F indices
  std::vector<int> hallucinated_;       // F indices of the hallucinated readings
  Eigen::VectorXd team_variance_;       // variance after them (empty = none)
  Eigen::VectorXd acquisition_map_;
  Estimates estimates_;
  std::deque<world::Cell> sme_history_;
  StageTimes times_;
  ReadingCounters counters_;
  int updates_ = 0;
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_JAMMER_LOCALIZER_H
