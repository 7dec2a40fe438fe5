// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATIONS_CSV_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATIONS_CSV_H

#include <ostream>
#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/iteration_row.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Write iterations.csv (header, then one line per row in the given order) to a stream. */
void writeIterations(std::ostream& out, const std::vector<IterationRow>& rows);

/**
 * @brief Read an iterations.csv: columns are found by header name, in any order; the contract's nine must be
 *        there, absent extras keep IterationRow's defaults, unknown columns are ignored.
 * @throw cli::UsageError naming file and line: unreadable or empty file, a missing column, a row with the wrong
 *        number of fields, a malformed value
 */
std::vector<IterationRow> readIterations(const std::string& path);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_ITERATIONS_CSV_H
