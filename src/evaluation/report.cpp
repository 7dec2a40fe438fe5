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
/** Method ranks in the paper's order: RIS, RM, A-UCB* (inf), A-UCB*, then anything else. */
std::vector<int> paperMethodOrder(const RunOrder& order)
{
  const int n_methods = static_cast<int>(order.methods().size());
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
  return rows;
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
  const std::size_t n_scenarios = order.scenarios().size();
  const std::vector<int> rows = paperMethodOrder(order);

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

bool hasSetColumns(const std::vector<IterationRow>& rows)
{
  return std::any_of(rows.begin(), rows.end(), [](const IterationRow& r) { return std::isfinite(r.ospa_m); });
}

void writeSetTable(std::ostream& o, const std::vector<IterationRow>& rows, const Summary& summary,
                   const RunOrder& order, int iteration, int trials)
{
  std::map<std::string, double> jammers;  // per scenario (the same in every row)
  for (const IterationRow& r : rows)
    if (std::isfinite(r.n_jammers))
      jammers[r.scenario] = r.n_jammers;
  o << "Several jammers, iteration " << iteration << ", " << trials
    << " trials: median [25%–75%] of the estimates, OSPA [m] (order 1, cutoff " << formatFixed(kOspaCutoffM, 0)
    << " m, BOE positions) and found_3m (true jammers paired with an estimate within " << formatFixed(kFoundRadiusM, 0)
    << " m); found all = share of trials with found_3m = jammers\n\n";
  o << "| Scenario | jammers | Method | estimates | OSPA [m] | found_3m | found all |\n";
  o << "|---|---|---|---|---|---|---|\n";
  static const Quantiles kNone;
  for (std::size_t s = 0; s < order.scenarios().size(); ++s)
    for (int m : paperMethodOrder(order))
    {
      auto it = summary.find(SummaryKey{static_cast<int>(s), m, iteration});
      if (it == summary.end())
        continue;
      auto get = [&](const char* metric) -> const Quantiles& {
        return it->second.count(metric) ? it->second.at(metric) : kNone;
      };
      const auto n = jammers.find(order.scenarios()[s]);
      const Quantiles& all = get("found_all");
      o << "| " << order.scenarios()[s] << " | " << (n == jammers.end() ? "–" : formatFixed(n->second, 0)) << " | "
        << methodDisplayName(order.methods()[m]) << " | " << cellText(get("n_estimates")) << " | "
        << cellText(get("ospa_m")) << " | " << cellText(get("found_3m")) << " | "
        << (all.count == 0 ? "–" : formatFixed(100.0 * all.median, 0) + " %") << " |\n";
    }
}

void writeFirstFound(std::ostream& o, const std::vector<IterationRow>& rows, const RunOrder& order)
{
  // (scenario, method) -> trial -> jammer -> first iteration it was found.
  std::map<std::pair<int, int>, std::map<int, std::map<int, int>>> first;
  std::map<std::pair<int, int>, double> jammers;
  for (const IterationRow& r : rows)
  {
    const std::pair<int, int> key{order.scenario(r.scenario), order.method(r.method)};
    std::map<int, int>& trial = first[key][r.trial];
    if (std::isfinite(r.n_jammers))
      jammers[key] = r.n_jammers;
    if (!r.found_ids)
      continue;
    for (int id : *r.found_ids)
    {
      auto at = trial.find(id);
      if (at == trial.end() || r.iteration < at->second)
        trial[id] = r.iteration;
    }
  }
  o << "First found: the iteration at which a true jammer (index in the scenario's jammers: list) was first paired "
       "with an estimate within "
    << formatFixed(kFoundRadiusM, 0) << " m, median [25%–75%] over the trials that found it\n\n";
  o << "| Scenario | Method | jammer | trials that found it | first found at iteration |\n";
  o << "|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < order.scenarios().size(); ++s)
    for (int m : paperMethodOrder(order))
    {
      const std::pair<int, int> key{static_cast<int>(s), m};
      const auto trials = first.find(key);
      const auto n = jammers.find(key);
      if (trials == first.end() || n == jammers.end())
        continue;
      for (int id = 0; id < static_cast<int>(n->second); ++id)
      {
        std::vector<double> at;
        for (const auto& t : trials->second)
          if (t.second.count(id))
            at.push_back(t.second.at(id));
        o << "| " << order.scenarios()[s] << " | " << methodDisplayName(order.methods()[m]) << " | " << id << " | "
          << at.size() << " / " << trials->second.size() << " | " << cellText(quantiles(at), 0) << " |\n";
      }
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
