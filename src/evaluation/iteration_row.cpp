// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/iteration_row.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "active_jammer_localization/cli/command_line.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
double readNumber(const std::string& text, const std::string& where)
{
  if (text == "nan")
    return std::numeric_limits<double>::quiet_NaN();
  return cli::parseNumber(where, text);
}

IterationColumn textColumn(const char* name, std::string IterationRow::*member)
{
  return {name, true, [member](const IterationRow& r) { return r.*member; },
          [member](IterationRow& r, const std::string& text, const std::string&) { r.*member = text; }};
}

template <typename T>
IterationColumn integerColumn(const char* name, T IterationRow::*member, bool required)
{
  return {name, required, [member](const IterationRow& r) { return std::to_string(r.*member); },
          [member](IterationRow& r, const std::string& text, const std::string& where) {
            const double v = readNumber(text, where);
            if (!std::isfinite(v) || v != std::floor(v))
              throw cli::UsageError(where + ": expected an integer, got '" + text + "'");
            r.*member = static_cast<T>(v);
          }};
}

/** A count held as a double so that an older file without the column reads as NaN. */
IterationColumn countColumn(const char* name, double IterationRow::*member)
{
  return {name, false,
          [member](const IterationRow& r) {
            return std::isfinite(r.*member) ? std::to_string(static_cast<long long>(r.*member)) : std::string("nan");
          },
          [member](IterationRow& r, const std::string& text, const std::string& where) {
            const double v = readNumber(text, where);
            if (!std::isnan(v) && (!std::isfinite(v) || v != std::floor(v) || v < 0.0))
              throw cli::UsageError(where + ": expected a count (integer >= 0) or nan, got '" + text + "'");
            r.*member = v;
          }};
}

IterationColumn fixedColumn(const char* name, double IterationRow::*member, int decimals, bool required)
{
  return {name, required, [member, decimals](const IterationRow& r) { return formatFixed(r.*member, decimals); },
          [member](IterationRow& r, const std::string& text, const std::string& where) {
            r.*member = readNumber(text, where);
          }};
}
}  // namespace

const std::vector<IterationColumn>& iterationColumns()
{
  static const std::vector<IterationColumn> columns{
      // The contract's nine (DESIGN.md "Evaluation tool contract").
      textColumn("scenario", &IterationRow::scenario),
      textColumn("method", &IterationRow::method),
      integerColumn("trial", &IterationRow::trial, true),
      integerColumn("iteration", &IterationRow::iteration, true),
      integerColumn("n_samples", &IterationRow::n_samples, true),
      fixedColumn("sme_m", &IterationRow::sme_m, 4, true),
      fixedColumn("boe_m", &IterationRow::boe_m, 4, true),
      fixedColumn("path_m", &IterationRow::path_m, 4, true),
      fixedColumn("wall_ms", &IterationRow::wall_ms, 3, true),
      // Several jammers, right after the nine (DESIGN.md).
      countColumn("n_jammers", &IterationRow::n_jammers),
      countColumn("n_estimates", &IterationRow::n_estimates),
      fixedColumn("ospa_m", &IterationRow::ospa_m, 4, false),
      countColumn("found_3m", &IterationRow::found_3m),
      // Teams, after the multi-jammer columns (DESIGN.md).
      countColumn("robots", &IterationRow::robots),
      fixedColumn("path_max_m", &IterationRow::path_max_m, 4, false),
      // Extras.
      fixedColumn("theta_m", &IterationRow::theta_m, 4, false),
      {"kappa", false, [](const IterationRow& r) { return kappaText(r.kappa); },
       [](IterationRow& r, const std::string& text, const std::string& where) { r.kappa = readNumber(text, where); }},
      fixedColumn("region_m", &IterationRow::region_m, 4, false),
      integerColumn("exploit", &IterationRow::exploit, false),
      integerColumn("stop", &IterationRow::stop, false),
      fixedColumn("refit_ms", &IterationRow::refit_ms, 3, false),
      fixedColumn("posterior_ms", &IterationRow::posterior_ms, 3, false),
      fixedColumn("acquisition_ms", &IterationRow::acquisition_ms, 3, false),
      fixedColumn("plan_ms", &IterationRow::plan_ms, 3, false),
      integerColumn("fit_failures", &IterationRow::fit_failures, false),
      {"found_ids", false, [](const IterationRow& r) { return foundIdsText(r.found_ids); },
       [](IterationRow& r, const std::string& text, const std::string& where) {
         r.found_ids = parseFoundIds(text, where);
       }},
  };
  return columns;
}

std::string foundIdsText(const std::optional<std::vector<int>>& ids)
{
  if (!ids)
    return "nan";
  if (ids->empty())
    return "none";
  std::string s;
  for (int id : *ids)
    s += (s.empty() ? "" : "+") + std::to_string(id);
  return s;
}

std::optional<std::vector<int>> parseFoundIds(const std::string& text, const std::string& where)
{
  if (text == "nan")
    return std::nullopt;
  std::vector<int> ids;
  if (text == "none")
    return ids;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, '+'))
  {
    const bool digits = !item.empty() && item.size() <= 9 && item.find_first_not_of("0123456789") == std::string::npos;
    if (!digits)
      throw cli::UsageError(where + ": expected jammer indices joined by '+' (e.g. 0+2), none or nan, got '" + text +
                            "'");
    ids.push_back(std::stoi(item));
  }
  if (ids.empty() || text.back() == '+')
    throw cli::UsageError(where + ": expected jammer indices joined by '+' (e.g. 0+2), none or nan, got '" + text +
                          "'");
  return ids;
}

std::string iterationsHeader()
{
  std::string h;
  for (const IterationColumn& c : iterationColumns())
    h += (h.empty() ? "" : ",") + c.name;
  return h;
}

std::string formatFixed(double v, int decimals)
{
  if (std::isnan(v))
    return "nan";
  if (std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  if (std::string(buf).find_first_not_of("-0.") == std::string::npos)  // "-0.0000"
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, 0.0);
  return buf;
}

double roundFixed(double v, int decimals)
{
  if (!std::isfinite(v))
    return v;
  return std::stod(formatFixed(v, decimals));
}

std::string kappaText(double kappa)
{
  std::ostringstream s;
  s << kappa;
  return s.str();
}

}  // namespace evaluation
}  // namespace active_jammer_localization
