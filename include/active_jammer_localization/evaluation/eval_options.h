// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_OPTIONS_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_OPTIONS_H

#include <cstdint>
#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/sensing.h"
#include "active_jammer_localization/evaluation/team.h"
#include "active_jammer_localization/localization/localizer_params.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Everything ajl_eval was asked to do (DESIGN.md "Evaluation tool contract"). */
struct EvalOptions
{
  std::vector<std::string> scenarios;  //!< scenario directories (or scenario.yaml paths)
  std::vector<std::string> methods{"aucb", "aucb_inf", "rm", "ris"};
  int trials = 100;
  std::string profile = "best";
  localization::LocalizerParams params;  //!< the profile with every override applied
  Sensing sensing;                       //!< where the agent reads, and its receiver noise (--sensing, --noise-model)
  Team team;                             //!< robots and their coordination (--robots, --coordination)
  std::vector<double> kappa_sweep;       //!< non-empty: one run per kappa, iterations cut at at_iteration
  int at_iteration = 30;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string out;
  int shard_index = 1;  //!< 1-based: this process runs trials t with t % shard_count == index - 1
  int shard_count = 1;
  bool progress = true;     //!< progress bar with ETA on stderr
  bool plots = true;        //!< run plot_results.py when python3 + matplotlib exist
  std::string plot_script;  //!< --plot-script; empty = search (evaluation/plots.h)
  std::vector<std::string> merge_inputs;  //!< --merge: result directories to merge into out (no trials run)
  bool help = false;
};

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_EVAL_OPTIONS_H
