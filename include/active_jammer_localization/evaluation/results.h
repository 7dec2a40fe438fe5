// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_RESULTS_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_RESULTS_H

#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/iteration_row.h"

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief The rows in canonical order: scenario and method in RunOrder (first appearance), then trial, iteration.
 * @throw cli::UsageError on two rows for the same scenario, method, trial and iteration (a shard merged twice)
 */
std::vector<IterationRow> canonicalRows(const std::vector<IterationRow>& rows);

/**
 * @brief Write the results of a run (or a merge) into out_dir: iterations.csv (canonical order), summary.csv,
 *        table.md (Table 1 at the last iteration, and at iteration 30 when the run is longer) and, in a kappa sweep,
 *        kappa_sweep.csv at the last iteration. timing.md is written by writeTiming().
 * @throw cli::UsageError on duplicate rows; std::runtime_error when a file cannot be written
 */
void writeResults(const std::string& out_dir, const std::vector<IterationRow>& rows);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_RESULTS_H
