// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "active_jammer_localization/evaluation/metrics.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
std::string cellText(const Quantiles& q, int decimals = 1)
{
  if (q.count == 0)
    return "–";
  return formatFixed(q.median, decimals) + " [" + formatFixed(q.q25, decimals) + "–" + formatFixed(q.q75, decimals) +
         "]";
}
}  // namespace

std::string methodDisplayName(const std::string& label)
{
  const std::string base = methodOfLabel(label);
  const std::string rest = label.size() > base.size() ? " " + label.substr(base.size() + 1) : "";
  if (base == "ris")
    return "RIS" + rest;
  if (base == "rm")
    return "RM" + rest;
  if (base == "aucb_inf")
    return "A-UCB* (δ=∞)" + rest;
  if (base == "aucb")
    return "A-UCB*" + rest;
  return label;
}

void writeTable(std::ostream& o, const Summary& summary, const RunOrder& order, int iteration, int trials)
{
  const int n_methods = static_cast<int>(order.methods().size());
  const std::size_t n_scenarios = order.scenarios().size();
  // Paper order: RIS, RM, A-UCB* (inf), A-UCB*, then anything else.
  std::vector<int> rows;
  for (const char* m : {"ris", "rm", "aucb_inf", "aucb"})
  {
    const int r = order.method(m);
    if (r < n_methods)
      rows.push_back(r);
  }
  for (int r = 0; r < n_methods; ++r)
    if (std::find(rows.begin(), rows.end(), r) == rows.end())
      rows.push_back(r);

  std::vector<bool> has_theta(n_scenarios, false);
  for (const auto& kv : summary)
    if (std::get<2>(kv.first) == iteration && kv.second.count("theta_m") && kv.second.at("theta_m").count > 0)
      has_theta[std::get<0>(kv.first)] = true;

  o << "Localisation error [m], median [25%–75%] over " << trials << " trials, iteration " << iteration << "\n\n";
  o << "| Method |";
  for (std::size_t s = 0; s < n_scenarios; ++s)
  {
    o << " " << order.scenarios()[s] << " SME | " << order.scenarios()[s] << " BOE |";
    if (has_theta[s])
      o << " " << order.scenarios()[s] << " θ |";
  }
  o << "\n|---|";
  for (std::size_t s = 0; s < n_scenarios; ++s)
    o << (has_theta[s] ? "---|---|---|" : "---|---|");
  o << "\n";
  for (int m : rows)
  {
    o << "| " << methodDisplayName(order.methods()[m]) << " |";
    for (std::size_t s = 0; s < n_scenarios; ++s)
    {
      auto it = summary.find(SummaryKey{static_cast<int>(s), m, iteration});
      static const Quantiles kNone;
      auto get = [&](const char* metric) -> const Quantiles& {
        if (it == summary.end() || !it->second.count(metric))
          return kNone;
        return it->second.at(metric);
      };
      o << " " << cellText(get("sme_m")) << " | " << cellText(get("boe_m")) << " |";
      if (has_theta[s])
        o << " " << cellText(get("theta_m")) << " |";
    }
    o << "\n";
  }
}

void writeTiming(std::ostream& o, const std::vector<IterationRow>& rows, const RunOrder& order, double run_seconds,
                 int jobs)
{
  const std::vector<std::string>& scenarios = order.scenarios();
  const std::vector<std::string>& methods = order.methods();
  o << "Wall time per BO iteration (plan + readings + update), median [25%–75%] over trials x iterations >= 1 [ms]\n\n";
  o << "| scenario | method | iteration | refit | posterior | acquisition | plan | iteration 0 (D0 fit) | trial total [s] |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (std::size_t m = 0; m < methods.size(); ++m)
    {
      std::vector<double> wall, refit, post, acq, plan, first;
      std::map<int, double> trial_total;
      for (const IterationRow& r : rows)
      {
        if (r.scenario != scenarios[s] || r.method != methods[m])
          continue;
        trial_total[r.trial] += r.wall_ms / 1000.0;
        if (r.iteration == 0)
        {
          first.push_back(r.wall_ms);
          continue;
        }
        wall.push_back(r.wall_ms);
        refit.push_back(r.refit_ms);
        post.push_back(r.posterior_ms);
        acq.push_back(r.acquisition_ms);
        plan.push_back(r.plan_ms);
      }
      if (wall.empty() && first.empty())
        continue;
      std::vector<double> totals;
      for (const auto& kv : trial_total)
        totals.push_back(kv.second);
      o << "| " << scenarios[s] << " | " << methods[m] << " | " << cellText(quantiles(wall)) << " | "
        << formatFixed(quantile(refit, 0.5), 1) << " | " << formatFixed(quantile(post, 0.5), 1) << " | "
        << formatFixed(quantile(acq, 0.5), 1) << " | " << formatFixed(quantile(plan, 0.5), 1) << " | "
        << formatFixed(quantile(first, 0.5), 1) << " | " << formatFixed(quantile(totals, 0.5), 2) << " |\n";
    }
  o << "\nStage columns are medians [ms]; refit = hyperparameter optimisation on refit iterations, else the "
       "regressor's O(n^2) update.\n";
  // Where the time goes: each stage's share of the summed stage times, all trials and iterations (D0 fit included).
  o << "\n| scenario | method | refit % | posterior % | acquisition % | plan % | mean per iteration incl. D0 [ms] |\n";
  o << "|---|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (std::size_t m = 0; m < methods.size(); ++m)
    {
      double sum[4] = {0, 0, 0, 0};
      double wall = 0.0;
      long count = 0;
      for (const IterationRow& r : rows)
      {
        if (r.scenario != scenarios[s] || r.method != methods[m])
          continue;
        const double v[4] = {r.refit_ms, r.posterior_ms, r.acquisition_ms, r.plan_ms};
        for (int i = 0; i < 4; ++i)
          if (std::isfinite(v[i]))
            sum[i] += v[i];
        if (std::isfinite(r.wall_ms))
          wall += r.wall_ms;
        ++count;
      }
      const double total = sum[0] + sum[1] + sum[2] + sum[3];
      if (count == 0 || total <= 0.0)
        continue;
      o << "| " << scenarios[s] << " | " << methods[m] << " | " << formatFixed(100.0 * sum[0] / total, 1) << " | "
        << formatFixed(100.0 * sum[1] / total, 1) << " | " << formatFixed(100.0 * sum[2] / total, 1) << " | "
        << formatFixed(100.0 * sum[3] / total, 1) << " | " << formatFixed(wall / static_cast<double>(count), 1)
        << " |\n";
    }
  if (run_seconds > 0)
    o << "Run wall time: " << formatFixed(run_seconds, 1) << " s with --jobs " << jobs << ".\n";
}

}  // namespace evaluation
}  // namespace active_jammer_localization
