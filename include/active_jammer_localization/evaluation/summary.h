// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SUMMARY_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SUMMARY_H

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "active_jammer_localization/evaluation/iteration_row.h"
#include "active_jammer_localization/evaluation/metrics.h"

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Scenarios and method labels in order of first appearance in the rows (the command's order in an
 *         unsharded run); every table and summary lists them in this order. */
class RunOrder
{
public:
  explicit RunOrder(const std::vector<IterationRow>& rows);

  const std::vector<std::string>& scenarios() const { return scenarios_; }
  const std::vector<std::string>& methods() const { return methods_; }
  /** @brief Rank of a scenario / method label (scenarios().size() / methods().size() when absent). */
  int scenario(const std::string& name) const;
  int method(const std::string& label) const;

private:
  std::vector<std::string> scenarios_, methods_;
};

/** @brief A metric summarised over trials: its summary.csv name and its value in a row (NaN = none). */
struct SummaryMetric
{
  std::string name;
  std::function<double(const IterationRow&)> value;
  /** @brief A 0/1 indicator summarised as the share of trials where it is 1 (in Quantiles::median; q25 and q75 are
   *         NaN), not by quantiles. */
  bool share = false;
};

/** @brief The metrics of summary.csv, in order: sme_m, boe_m, theta_m, path_m, then the multi-jammer ospa_m,
 *         n_estimates, found_3m (quantiles) and found_all (share of trials with found_3m == n_jammers). */
const std::vector<SummaryMetric>& summaryMetrics();

/** @brief (scenario rank, method rank, iteration). */
using SummaryKey = std::tuple<int, int, int>;
/** @brief Quantiles over trials of each summary metric, per scenario, method and iteration. */
using Summary = std::map<SummaryKey, std::map<std::string, Quantiles>>;

/** @brief Quantiles over trials of every summaryMetrics() entry. */
Summary summarize(const std::vector<IterationRow>& rows, const RunOrder& order);

/** @brief summary.csv: `scenario,method,iteration,metric,median,q25,q75` (metrics without a finite value left out;
 *         a share metric's median is the share, its q25 and q75 are nan). */
void writeSummaryCsv(std::ostream& out, const Summary& summary, const RunOrder& order);

/** @brief Label of a method in a kappa sweep: "aucb@kappa=0.5". */
std::string kappaSweepLabel(const std::string& method, double kappa);
/** @brief Method of a label: "aucb@kappa=0.5" -> "aucb", "rm" -> "rm". */
std::string methodOfLabel(const std::string& label);

/** @brief True when the labels carry `@kappa=` (a --kappa-sweep run). */
bool isKappaSweep(const RunOrder& order);

/** @brief kappa_sweep.csv: `scenario,method,kappa,iteration,metric,median,q25,q75` of sme_m, boe_m, theta_m at
 *         `iteration`, for the labels `method@kappa=K`. */
void writeKappaSweepCsv(std::ostream& out, const Summary& summary, const RunOrder& order, int iteration);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_SUMMARY_H
