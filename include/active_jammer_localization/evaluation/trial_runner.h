// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TRIAL_RUNNER_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TRIAL_RUNNER_H

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/eval_scenario.h"
#include "active_jammer_localization/evaluation/iteration_row.h"
#include "active_jammer_localization/evaluation/sensing.h"
#include "active_jammer_localization/evaluation/team.h"
#include "active_jammer_localization/localization/localizer_params.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief One trial to run: a method (or a kappa-sweep label of it) and the trial index. */
struct TrialTask
{
  std::string method = "aucb";  //!< strategy name (planning::samplingStrategyNames())
  std::string label = "aucb";   //!< method column of the rows ("aucb@kappa=0.5" in a sweep)
  double kappa = 2.0;           //!< UCB kappa of this trial
  int trial = 0;                //!< trial index t (0-based); fixes the trial's seed
};

/** @brief The random streams of a trial, all drawn from the trial seed. */
enum class TrialStream : unsigned
{
  kStart = 1,  //!< the start cell
  kD0 = 2,     //!< the D0 cells
  kNoise = 3,     //!< the reading noise, in reading order
  kReceiver = 4,  //!< the agent receiver's correlated noise and offset (Sensing::noise, ar1)
  kOutliers = 5   //!< the agent's injected outliers (Sensing::noise.outlier_rate)
};

/** @brief Seed of trial t of a run: a hash of (run seed, t). */
std::uint64_t trialSeed(std::uint64_t run_seed, int trial);

/** @brief Generator of one stream of a trial; robot > 0: that team robot's own stream (robot 0 = the lone robot's). */
std::mt19937 trialStream(std::uint64_t trial_seed, TrialStream stream, int robot = 0);

/**
 * @brief Runs one trial of the BO loop on a scenario: D0 (b0 distinct cells uniform from F), then `iterations`
 *        times plan -> readings (b_n at the waypoints, or along the driven path: Sensing) -> update, with a row
 *        after D0 and after every iteration. A team (Team::robots > 1): every robot plans once per iteration, in
 *        index order (coordinated: each commits its target and reading cells for the next), then the readings of
 *        all of them, robot 0's first, update the one model.
 *
 * The trial seed fixes the start cell, the D0 cells and the noise stream, so every method (and kappa) of a trial
 * starts from the same cell with the same D0 and gets the same sequence of noise draws. Thread-safe: run() may be
 * called concurrently (each call has its own localizer and generators).
 */
class TrialRunner
{
public:
  /**
   * @param[in] scenario loaded scenario (must outlive the runner)
   * @param[in] params localizer settings (the profile with every override); strategy, kappa, iterations, noise
   *            and seed are set per trial
   * @param[in] run_seed --seed of the run
   * @param[in] iterations BO iterations per trial
   * @param[in] sensing where the agent reads and its receiver noise
   * @param[in] team robots and their coordination
   * @throw std::invalid_argument on invalid receiver noise settings, robots < 1 or more robots than F has cells
   */
  TrialRunner(const EvalScenario& scenario, const localization::LocalizerParams& params, std::uint64_t run_seed,
              int iterations, const Sensing& sensing = Sensing(), const Team& team = Team());

  /** @brief The rows of one trial: iterations + 1 of them, iteration 0 = after D0.
   *  @throw std::exception from the localizer (invalid settings, an empty F) */
  std::vector<IterationRow> run(const TrialTask& task) const;

private:
  const EvalScenario& scenario_;
  localization::LocalizerParams params_;
  std::uint64_t run_seed_;
  int iterations_;
  Sensing sensing_;
  Team team_;
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_TRIAL_RUNNER_H
