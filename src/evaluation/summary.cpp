// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/summary.h"

#include <algorithm>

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
  static const std::vector<SummaryMetric> metrics{{"sme_m", &IterationRow::sme_m},
                                                  {"boe_m", &IterationRow::boe_m},
                                                  {"theta_m", &IterationRow::theta_m},
                                                  {"path_m", &IterationRow::path_m}};
  return metrics;
}

Summary summarize(const std::vector<IterationRow>& rows, const RunOrder& order)
{
  std::map<SummaryKey, std::map<std::string, std::vector<double>>> values;
  for (const IterationRow& r : rows)
  {
    auto& slot = values[SummaryKey{order.scenario(r.scenario), order.method(r.method), r.iteration}];
    for (const SummaryMetric& m : summaryMetrics())
      slot[m.name].push_back(r.*m.value);
  }
  Summary out;
  for (const auto& kv : values)
    for (const auto& mv : kv.second)
      out[kv.first][mv.first] = quantiles(mv.second);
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
