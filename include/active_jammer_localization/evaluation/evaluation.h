// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVALUATION_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVALUATION_H

#include <ostream>

#include "active_jammer_localization/evaluation/eval_options.h"

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief Run ajl_eval: load every scenario, run the trials of this shard on `jobs` threads, write OUT/iterations.csv,
 *        summary.csv, table.md, timing.md (+ kappa_sweep.csv) and the figures; or, with merge_inputs, merge result
 *        directories into OUT.
 * @param[in] log progress and info (stderr in ajl_eval)
 * @throw cli::UsageError on an unreadable scenario or input (exit 2); std::runtime_error when a trial fails or a
 *        file cannot be written
 */
void runEvaluation(const EvalOptions& options, std::ostream& log);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVALUATION_H
