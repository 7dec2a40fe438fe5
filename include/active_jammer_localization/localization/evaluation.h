// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_EVALUATION_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_EVALUATION_H

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "active_jammer_localization/field/receiver_noise.h"
#include "active_jammer_localization/localization/localizer_params.h"

namespace active_jammer_localization
{
namespace localization
{
/** @brief Bad command line or inconsistent inputs of the evaluation (exit code 2). */
class EvalUsageError : public std::runtime_error
{
public:
  explicit EvalUsageError(const std::string& message) : std::runtime_error(message) {}
};

/** @brief Everything ajl_eval was asked to do (DESIGN.md "Evaluation tool contract"). */
struct EvalOptions
{
  std::vector<std::string> scenarios;  //!< scenario directories (or scenario.yaml paths)
  std::vector<std::string> methods{"aucb", "aucb_inf", "rm", "ris"};
  int trials = 100;
  std::string profile = "best";
  LocalizerParams params;              //!< the profile with every override applied
  /** @brief "waypoints": b_n readings per iteration at the waypoints (the paper); "path": a reading every
   *         reading_spacing_m along the whole driven path (RIS, which does not drive: b_n at its cells). */
  std::string sensing = "waypoints";
  double reading_spacing_m = 0.0;      //!< path sensing: metres between readings; 0 = one per cell step
  field::ReceiverNoiseParams noise;    //!< receiver noise of the agent's readings (iid: the scenario's sigma^2)
  std::vector<double> kappa_sweep;     //!< non-empty: one run per kappa, iterations cut at at_iteration
  int at_iteration = 30;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string out;
  int shard_index = 1;                 //!< 1-based: this process runs trials t with t % shard_count == index - 1
  int shard_count = 1;
  bool progress = true;                //!< progress bar with ETA on stderr
  bool plots = true;                   //!< call scripts/plot_results.py when python3 + matplotlib exist
  std::vector<std::string> merge_inputs;  //!< --merge: result directories to merge into out (no trials run)
  bool help = false;
};

/** @brief The usage text (flags, defaults). */
std::string evalUsage();

/**
 * @brief Parse ajl_eval's arguments (argv[0] skipped).
 * @throw EvalUsageError naming the flag on an unknown flag, a missing or malformed value, or a missing --out /
 *        --scenario
 */
EvalOptions parseEvalArgs(const std::vector<std::string>& args);

/** @brief One row of iterations.csv. */
struct IterationRow
{
  std::string scenario;
  std::string method;  //!< method label (method, or method@kappa=K in a sweep)
  int trial = 0;
  int iteration = 0;
  long n_samples = 0;
  double sme_m = 0.0;
  double boe_m = 0.0;
  double path_m = 0.0;   //!< cumulative walked distance [m]
  double wall_ms = 0.0;  //!< wall time of this iteration (plan + readings + update) [ms]
  // extra columns
  double theta_m = 0.0;  //!< physics-mean estimate error (NaN without it)
  double kappa = 0.0;
  double region_m = 0.0; //!< credible-region radius [m] (NaN without variance)
  int exploit = 0;
  int stop = 0;
  double refit_ms = 0.0;
  double posterior_ms = 0.0;
  double acquisition_ms = 0.0;
  double plan_ms = 0.0;
  int fit_failures = 0;  //!< refits so far whose every start failed (the previous hyperparameters stayed)
};

/** @brief The header of iterations.csv (the contract's 9 columns, then the extras). */
std::string iterationsHeader();

/** @brief Run the evaluation (or the merge) and write OUT/iterations.csv, summary.csv, table.md, timing.md, figures.
 *  @param[in] log progress/info stream (stderr in ajl_eval)
 *  @throw EvalUsageError on unreadable scenarios or inputs, std::runtime_error on I/O failures */
void runEvaluation(const EvalOptions& options, std::ostream& log);

/** @brief Parse + run, mapping errors to exit codes: 0 ok, 2 usage/input error, 1 other failure. */
int evalMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/** @brief Read an iterations.csv. @throw EvalUsageError naming file and line */
std::vector<IterationRow> readIterations(const std::string& path);

/** @brief Write iterations.csv, summary.csv, table.md (and kappa_sweep.csv when labels carry @kappa=). */
void writeResults(const std::string& out_dir, const std::vector<IterationRow>& rows, int at_iteration);

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_EVALUATION_H
