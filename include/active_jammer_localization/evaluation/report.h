// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_REPORT_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_REPORT_H

#include <ostream>
#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/iteration_row.h"
#include "active_jammer_localization/evaluation/summary.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Name of a method label in tables: "aucb" -> "A-UCB*", "aucb@kappa=0.5" -> "A-UCB* kappa=0.5". */
std::string methodDisplayName(const std::string& label);

/**
 * @brief One Table 1 block of table.md (paper layout: methods RIS, RM, A-UCB* (δ=∞), A-UCB*, then any other;
 *        per scenario SME and BOE median [q25–q75], and θ where a method has it) at `iteration`.
 * @param[in] trials number of trials, for the caption
 */
void writeTable(std::ostream& out, const Summary& summary, const RunOrder& order, int iteration, int trials);

/** @brief True when some row has the multi-jammer columns (ospa_m finite): files of older versions do not. */
bool hasSetColumns(const std::vector<IterationRow>& rows);

/**
 * @brief The multi-jammer block of table.md at `iteration`: per scenario and method (paper order) the true jammers,
 *        and median [q25–q75] over trials of the estimates, OSPA and found_3m, and the share of trials that found
 *        every jammer (found_3m == n_jammers).
 */
void writeSetTable(std::ostream& out, const std::vector<IterationRow>& rows, const Summary& summary,
                   const RunOrder& order, int iteration, int trials);

/**
 * @brief When each true jammer was first found (found_ids): per scenario, method and jammer index, the trials that
 *        found it at some iteration and the median [q25–q75] over them of the first such iteration.
 */
void writeFirstFound(std::ostream& out, const std::vector<IterationRow>& rows, const RunOrder& order);

/**
 * @brief timing.md: wall time per iteration and per stage (refit, posterior, acquisition, plan), per scenario and
 *        method, and each stage's share of the summed stage times.
 * @param[in] run_seconds wall time of the whole run [s]; <= 0 leaves the line out (a merge)
 * @param[in] jobs --jobs of the run, for that line
 */
void writeTiming(std::ostream& out, const std::vector<IterationRow>& rows, const RunOrder& order, double run_seconds,
                 int jobs);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_REPORT_H
