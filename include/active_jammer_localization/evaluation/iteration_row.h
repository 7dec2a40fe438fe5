// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATION_ROW_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATION_ROW_H

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief One row of iterations.csv: one trial of one method on one scenario after one iteration. */
struct IterationRow
{
  std::string scenario;
  std::string method;  //!< method label (method, or method@kappa=K in a sweep)
  int trial = 0;
  int iteration = 0;   //!< 0 = after D0 only
  long n_samples = 0;  //!< readings in the model
  double sme_m = 0.0;    //!< SME error: argmax of the GP mean to the nearest true jammer [m]
  double boe_m = 0.0;    //!< BOE error: cell of the best reading to the nearest true jammer [m]
  double path_m = 0.0;   //!< cumulative walked distance [m]
  double wall_ms = 0.0;  //!< wall time of this iteration (plan + readings + update) [ms]
  // Extra columns (NaN = not in the file read).
  // Several jammers (DESIGN.md), for every scenario; counts are integers, NaN only when read from an older file.
  double n_jammers = std::numeric_limits<double>::quiet_NaN();    //!< true jammers of the scenario
  double n_estimates = std::numeric_limits<double>::quiet_NaN();  //!< jammer estimates reported (0..max_jammers)
  /** @brief OSPA (order 1, cutoff 20 m) between the true jammers and the estimates' BOE positions [m] */
  double ospa_m = std::numeric_limits<double>::quiet_NaN();
  double found_3m = std::numeric_limits<double>::quiet_NaN();  //!< true jammers paired with an estimate within 3 m
  // Teams (DESIGN.md): NaN only when read from an older file.
  double robots = std::numeric_limits<double>::quiet_NaN();  //!< robots of the trial (path_m sums their paths)
  /** @brief Cumulative over the iterations of the longest single path of each iteration [m]: the robots drive at
   *         once, so this is the elapsed-time proxy (= path_m for one robot). */
  double path_max_m = std::numeric_limits<double>::quiet_NaN();
  double theta_m = std::numeric_limits<double>::quiet_NaN();   //!< physics-mean estimate error [m]
  double kappa = std::numeric_limits<double>::quiet_NaN();     //!< UCB kappa of the trial
  double region_m = std::numeric_limits<double>::quiet_NaN();  //!< credible-region radius [m]
  int exploit = 0;  //!< 0 acquisition target, 1 exploitation step, 2 local exploitation step, 3 search
  int stop = 0;     //!< 1 when the stop rule held
  double refit_ms = std::numeric_limits<double>::quiet_NaN();
  double posterior_ms = std::numeric_limits<double>::quiet_NaN();
  double acquisition_ms = std::numeric_limits<double>::quiet_NaN();
  double plan_ms = std::numeric_limits<double>::quiet_NaN();
  int fit_failures = 0;  //!< refits so far whose every start failed (the previous hyperparameters stayed)
  /** @brief The true jammers counted in found_3m, by their index in the scenario's `jammers:` list (column
   *         `found_ids`: "0+2", "none"); absent when read from an older file ("nan"). */
  std::optional<std::vector<int>> found_ids;
};

/**
 * @brief One column of iterations.csv: its name, how a row writes it, how a file's text sets it back.
 *
 * The file layout is the list iterationColumns() returns; the writer and the reader only walk it, so a new
 * column (e.g. the team columns `robots,path_max_m`) is one IterationRow field and one entry.
 */
struct IterationColumn
{
  std::string name;
  /** @brief One of the contract's fixed nine (DESIGN.md): a file without it is refused. Others may be absent. */
  bool required = false;
  std::function<std::string(const IterationRow&)> write;
  /** @brief Set the row from the cell's text; `where` ("file:line column name") prefixes error messages.
   *  @throw cli::UsageError on a malformed value */
  std::function<void(IterationRow&, const std::string& text, const std::string& where)> read;
};

/** @brief The columns in file order: the contract's nine, then the extras (DESIGN.md). */
const std::vector<IterationColumn>& iterationColumns();

/** @brief Text of a found_ids cell: "0+2", "none" for an empty list, "nan" when absent. */
std::string foundIdsText(const std::optional<std::vector<int>>& ids);
/** @brief Inverse of foundIdsText(). @throw cli::UsageError naming `where` on a malformed cell */
std::optional<std::vector<int>> parseFoundIds(const std::string& text, const std::string& where);

/** @brief The header line of iterations.csv (no newline). */
std::string iterationsHeader();

/** @brief v with `decimals` fixed decimals; "nan", "inf", "-inf" for non-finite values; never "-0.000". */
std::string formatFixed(double v, int decimals);

/** @brief v rounded through its formatFixed() text (non-finite unchanged), so merged shards reproduce summaries
 *         bit for bit. */
double roundFixed(double v, int decimals);

/** @brief Shortest text of a kappa (std::ostream default: 6 significant digits), as in labels `aucb@kappa=0.5`. */
std::string kappaText(double kappa);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATION_ROW_H
