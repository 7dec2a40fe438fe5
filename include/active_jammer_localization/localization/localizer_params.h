// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_LOCALIZER_PARAMS_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_LOCALIZER_PARAMS_H

#include <optional>
#include <string>

#include "active_jammer_localization/gp/model_bounds.h"
#include "active_jammer_localization/gp/refit_policy.h"
#include "active_jammer_localization/localization/peak_finder.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief GP prior mean of the surrogate. */
enum class MeanKind
{
  Zero,        //!< the paper: zero mean on standardised targets
  Constant,    //!< a fitted constant
  LogDistance  //!< physics mean P0 - 10 gamma log10(d(x, theta)) with a learned source theta (a third estimate)
};

/** @brief "zero", "constant", "log_distance". @throw std::invalid_argument naming the value */
MeanKind meanKindFromString(const std::string& name);
const char* meanKindName(MeanKind kind);

/**
 * @brief Every setting of the BO loop (JammerLocalizer) and of one evaluation trial.
 *
 * The values written here are the paper's (Sec. 4): b0 = 35, b_n = 2, kappa = 2, delta = 50, noise 2.5 dB^2,
 * 80 iterations, 3 restarts, zero mean, full refit every iteration. paperProfile() returns exactly these,
 * bestProfile() our default (see docs/LOCALIZATION.md for each change and its ablation).
 */
struct LocalizerParams : gp::RefitParams, gp::ModelBounds, PeakParams
{
  // --- Data (paper Sec. 4) ---
  int initial_readings = 35;      //!< b0: crowdsourced readings in D0, cells uniform from F (distinct) [35]
  int readings_per_iteration = 2; //!< b_n: readings per BO iteration [2]
  int iterations = 80;            //!< N: BO iterations of an evaluation trial [80]
  /** @brief Measurement noise variance sigma^2 [dB^2], > 0; absent = the scenario's measurement.noise_variance
   *         (whose default is the paper's 2.5). */
  std::optional<double> noise_variance_db2;

  // --- Acquisition ---
  std::string acquisition = "ucb";  //!< "ucb" | "ei" | "pi" | "thompson" [ucb]
  double kappa = 2.0;               //!< UCB exploration weight [2]

  // --- Planning (A-UCB*, paper Sec. 3.3) ---
  std::string strategy = "aucb";    //!< "aucb" | "aucb_inf" | "rm" | "ris" [aucb]
  double budget_steps = 50.0;       //!< delta: grid steps per iteration, >= 1 or inf (no cut) [50]
  /** @brief lambda_len, lambda_info: edge cost (lambda_len - lambda_info a~) |x - x'| [1/m]. The paper gives no
   *         values; ours keep every cost positive (lambda_len > lambda_info) with a 2:1 ratio [1.0, 0.5]. */
  double lambda_len = 1.0;
  double lambda_info = 0.5;
  int connectivity = 8;             //!< 8 (no corner cutting) or 4 [8]

  // --- Surrogate ---
  MeanKind mean = MeanKind::Zero;   //!< prior mean [Zero = paper]
  /** @brief Readings within floor_band_db of measurement.floor_dbm get floor_noise_factor x noise (censored
   *         information). No effect on scenarios without a floor. [false = paper] */
  bool floor_noise = false;
  double floor_band_db = 3.2;       //!< [dB]
  double floor_noise_factor = 10.0; //!< [-]
  /** @brief Outlier gate (a robust likelihood, 0 = off: Gaussian): a reading whose value lies more than outlier_gate
   *         predictive standard deviations (posterior before its batch, plus the fitted noise) *and* more than
   *         outlier_gate_db from the posterior mean at its position gets its noise scaled by (nu + z^2) / (nu + 1),
   *         nu = outlier_dof (one IRLS step of a Student-t likelihood), and does not count for the BOE. The dB margin
   *         keeps the first reading at a sharp peak (10-20 dB above its neighbours, where the posterior is
   *         confident) out of the gate. Needs a fitted model: D0 is never gated. [0] */
  double outlier_gate = 0.0;
  double outlier_gate_db = 20.0;    //!< [dB]
  double outlier_dof = 4.0;         //!< nu of the Student-t weight [4]
  // Refit policy: the inherited gp::RefitParams fields restarts, warm_restarts, refit_every, refit_growth,
  // refit_cold, max_fit_iterations, warm_max_fit_iterations (defaults = the paper's), lml_max_cells, applied by
  // gp::RefitPolicy. Model size: the inherited gp::ModelBounds fields exact_max_readings, inducing_max, applied by
  // gp::BoundedGpSurrogate (the paper's sampling never reaches them).

  // --- Exploitation (ours) ---
  /** @brief When the credible region (cells whose UCB reaches the best LCB, beta = region_beta) fits in a disc of
   *         exploit_radius_m around the SME estimate, target the highest-mean unmeasured cell of the region instead
   *         of the UCB argmax, so that readings land on the peak. Only when the best reading so far also lies in that
   *         disc (the model's peak is backed by a measurement), and only for acquisition-driven strategies. [false] */
  bool exploit = false;
  double exploit_radius_m = 12.0;   //!< [m]
  double region_beta = 2.0;         //!< credible region: mu + beta sigma >= max(mu - beta sigma) [-]
  /** @brief Local (trust-region) exploitation: every local_every-th plan, while the model's peak is backed by the
   *         best reading (SME within exploit_radius_m of the BOE), target the highest-acquisition unmeasured cell
   *         within local_radius_m of the SME, if its UCB still exceeds the best reading (improvement possible there)
   *         and the SME lies within one iteration's budget (budget_steps cells) of the agent.
   *         The other plans explore globally. Finishes a found peak without waiting for the global credible region to
   *         shrink (the jammer field's peak is sharp, docs/LOCALIZATION.md). 0 = off [0]. */
  int local_every = 0;
  double local_radius_m = 12.0;     //!< [m]
  /** @brief Give a peak up after this many consecutive local steps that did not raise the best reading, until the
   *         best reading rises again (like TuRBO's failure tolerance); 0 = never (docs/RESULTS.md compares 4). [0] */
  int local_patience = 0;

  // --- Several jammers (ours): the inherited PeakParams fields max_jammers, peak_prominence_db,
  // peak_floor_margin_db, lobe_ref_distance_m, lobe_margin_db (the same in both profiles) only read the model.
  /** @brief Keep searching once the first jammer estimate is measured out (its best reading within
   *         exploit_radius_m of its peak, no unmeasured cell within local_radius_m whose UCB beats that reading):
   *         refine a newer unfinished estimate with the local step, else plan on the unexplained UCB, mean + kappa
   *         sigma minus the highest of the floor test (floor + peak_floor_margin_db) and the lobe test (free-space
   *         envelope + lobe_margin_db) of the finished estimates, while it is positive somewhere (a jammer the list
   *         would report can still be there) and the list has fewer than max_jammers (docs/LOCALIZATION.md,
   *         "Searching for further jammers"). Acquisition strategies only. [false] */
  bool search_jammers = false;
  /** @brief The search heads first for the unread cell of largest unexplained UCB among those where the posterior
   *         mean itself comes within this many dB of those tests (a bump the readings show: a jammer near them, not
   *         yet at them); elsewhere the unexplained UCB is mostly variance. Finite; far below 0 (e.g. -1000) turns
   *         the preference off (docs/RESULTS.md, "A bump the readings show"). [5] */
  double search_evidence_db = 5.0;
  /** @brief Give that preference up after this many search plans on such cells that brought neither a new best
   *         reading nor a new estimate, until one of them comes (a bump that is a lobe of a finished estimate
   *         holds the robot otherwise); 0 = never (docs/RESULTS.md, "A bump that gives nothing"). [25] */
  int search_evidence_patience = 25;
  /** @brief Before those, the search goes to the cell where one more jammer would explain the readings' excess over
   *         the finished estimates' fitted envelopes best (SourceScan), when that lowers the sum of squared excesses
   *         by at least this many nominal noise variances; 0 = off (docs/LOCALIZATION.md, "Searching for further
   *         jammers", item 5; docs/RESULTS.md, "A jammer only its shoulder shows"). [25] */
  double search_scan_gain = 25.0;

  // --- Teams (ours; JammerLocalizer::commit()) ---
  /** @brief Hallucinated readings per committed robot: at most this many of its reading cells, evenly spread along
   *         them (the last one included), shrink the variance the next robots plan on (GP-BUCB). [8] */
  int team_hallucinations = 8;

  // --- Stop rule (reported, the evaluation always runs `iterations`) ---
  int stop_window = 10;             //!< SME estimate within stop_radius_m for this many updates [10]
  double stop_radius_m = 4.0;       //!< [m]
  double stop_region_m = 6.0;       //!< and the credible region radius at most this [m]

  unsigned int seed = 1;            //!< seed of the GP restarts, the strategy and Thompson sampling [1]
};

/** @brief The paper's exact configuration (zero mean, two-scale kernel, full cold refit with 3 restarts each
 *         iteration, UCB kappa = 2, A-UCB* delta = 50, b0 = 35, b_n = 2). */
LocalizerParams paperProfile();

/** @brief Our default: floor noise, warm refits when the data grew by 20 % (at most every 10 updates) with rank-b
 *         updates between, the exploitation step and local exploitation at every plan; zero mean (the physics mean
 *         is `mean = LogDistance`). */
LocalizerParams bestProfile();

/** @brief "paper" or "best". @throw std::invalid_argument naming the value */
LocalizerParams profileByName(const std::string& name);

/** @brief Check ranges. @throw std::invalid_argument naming the offending field */
void validate(const LocalizerParams& params);

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_LOCALIZER_PARAMS_H
