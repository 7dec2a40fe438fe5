// SPDX-License-Identifier: BSD-3-Clause
// Hand-made iterations.csv rows for the summary, report and results tests.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_EVALUATION_EVAL_TEST_ROWS_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_EVALUATION_EVAL_TEST_ROWS_H

#include <string>
#include <vector>

#include "active_jammer_localization/evaluation/iteration_row.h"

namespace ajl_eval_test
{
using active_jammer_localization::evaluation::IterationRow;

inline IterationRow row(const std::string& scenario, const std::string& method, int trial, int iteration, double boe,
                        double sme)
{
  IterationRow r;
  r.scenario = scenario;
  r.method = method;
  r.trial = trial;
  r.iteration = iteration;
  r.n_samples = 35 + 2 * iteration;
  r.boe_m = boe;
  r.sme_m = sme;
  r.path_m = 10.0 * iteration;
  r.wall_ms = 2.0;
  r.refit_ms = 1.0;
  r.posterior_ms = 0.5;
  r.acquisition_ms = 0.25;
  r.plan_ms = 0.25;
  return r;
}

/** Scenario "b" before "a", methods "aucb" before "ris"; trials 0..2, iterations 0..1; boe = trial + iteration. */
inline std::vector<IterationRow> sampleRows()
{
  std::vector<IterationRow> rows;
  for (const char* s : {"b", "a"})
    for (const char* m : {"aucb", "ris"})
      for (int t = 0; t < 3; ++t)
        for (int it = 0; it < 2; ++it)
          rows.push_back(row(s, m, t, it, t + it, 2.0 * (t + it)));
  return rows;
}
}  // namespace ajl_eval_test

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_EVALUATION_EVAL_TEST_ROWS_H
