// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
const char* const kSweepTag = "@kappa=";

int rankOf(const std::vector<std::string>& list, const std::string& item)
{
  return static_cast<int>(std::find(list.begin(), list.end(), item) - list.begin());
}

/** The share of the finite values that are 1, as the median (q25, q75 NaN). */
Quantiles shareOf(const std::vector<double>& values)
{
  Quantiles q;
  q.q25 = q.q75 = std::numeric_limits<double>::quiet_NaN();
  double ones = 0.0;
  for (double v : values)
    if (std::isfinite(v))
    {
      ++q.count;
      ones += v == 1.0 ? 1.0 : 0.0;
    }
  q.median = q.count > 0 ? ones / q.count : std::numeric_limits<double>::quiet_NaN();
  return q;
}

void addOnce(std::vector<std::string>& list, const std::string& item)
{
  if (std::find(list.begin(), list.end(), item) == list.end())
    list.push_back(item);
}
}  // namespace

RunOrder::RunOrder(const std::vector<IterationRow>& rows)
{
  for (const IterationRow& row : rows)
  {
    addOnce(scenarios_, row.scenario);
    addOnce(methods_, row.method);
  }
}

int RunOrder::scenario(const std::string& name) const
{
  return rankOf(scenarios_, name);
}

int RunOrder::method(const std::string& label) const
{
  return rankOf(methods_, label);
}

const std::vector<SummaryMetric>& summaryMetrics()
{
  auto field = [](double IterationRow::*member) { return [member](const IterationRow& r) { return r.*member; }; };
  static const std::vector<SummaryMetric> metrics{
      {"sme_m", field(&IterationRow::sme_m)},
      {"boe_m", field(&IterationRow::boe_m)},
      {"theta_m", field(&IterationRow::theta_m)},
      {"path_m", field(&IterationRow::path_m)},
      {"ospa_m", field(&IterationRow::ospa_m)},
      {"n_estimates", field(&IterationRow::n_estimates)},
      {"found_3m", field(&IterationRow::found_3m)},
      {"found_all",
       [](const IterationRow& r) {
         if (std::isnan(r.found_3m) || std::isnan(r.n_jammers))
           return std::numeric_limits<double>::quiet_NaN();
         return r.found_3m == r.n_jammers ? 1.0 : 0.0;
       },
       true},
  };
  return metrics;
}

Summary summarize(const std::vector<IterationRow>& rows, const RunOrder& order)
{
  std::map<SummaryKey, std::map<std::string, std::vector<double>>> values;
  for (const IterationRow& r : rows)
  {
    auto& slot = values[SummaryKey{order.scenario(r.scenario), order.method(r.method), r.iteration}];
    for (const SummaryMetric& m : summaryMetrics())
      slot[m.name].push_back(m.value(r));
  }
  Summary out;
  for (const auto& kv : values)
    for (const SummaryMetric& m : summaryMetrics())
    {
      const std::vector<double>& v = kv.second.at(m.name);
      out[kv.first][m.name] = m.share ? shareOf(v) : quantiles(v);
    }
  return out;
}

void writeSummaryCsv(std::ostream& o, const Summary& summary, const RunOrder& order)
{
  o << "scenario,method,iteration,metric,median,q25,q75\n";
  for (const auto& kv : summary)
    for (const SummaryMetric& m : summaryMetrics())
    {
      auto it = kv.second.find(m.name);
      if (it == kv.second.end() || it->second.count == 0)
        continue;
      o << order.scenarios()[std::get<0>(kv.first)] << ',' << order.methods()[std::get<1>(kv.first)] << ','
        << std::get<2>(kv.first) << ',' << m.name << ',' << formatFixed(it->second.median, 4) << ','
        << formatFixed(it->second.q25, 4) << ',' << formatFixed(it->second.q75, 4) << "\n";
    }
}

std::string kappaSweepLabel(const std::string& method, double kappa)
{
  return method + kSweepTag + kappaText(kappa);
}

std::string methodOfLabel(const std::string& label)
{
  return label.substr(0, label.find('@'));
}

bool isKappaSweep(const RunOrder& order)
{
  for (const std::string& m : order.methods())
    if (m.find(kSweepTag) != std::string::npos)
      return true;
  return false;
}

void writeKappaSweepCsv(std::ostream& o, const Summary& summary, const RunOrder& order, int iteration)
{
  o << "scenario,method,kappa,iteration,metric,median,q25,q75\n";
  for (const auto& kv : summary)
  {
    const std::string& label = order.methods()[std::get<1>(kv.first)];
    const auto at = label.find(kSweepTag);
    if (at == std::string::npos || std::get<2>(kv.first) != iteration)
      continue;
    for (const char* m : {"sme_m", "boe_m", "theta_m"})
    {
      auto it = kv.second.find(m);
      if (it == kv.second.end() || it->second.count == 0)
        continue;
      o << order.scenarios()[std::get<0>(kv.first)] << ',' << label.substr(0, at) << ','
        << label.substr(at + std::char_traits<char>::length(kSweepTag)) << ',' << iteration << ',' << m << ','
        << formatFixed(it->second.median, 4) << ',' << formatFixed(it->second.q25, 4) << ','
        << formatFixed(it->second.q75, 4) << "\n";
    }
  }
}

}  // namespace evaluation
}  // namespace active_jammer_localization
