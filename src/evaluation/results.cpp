// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <tuple>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/iterations_csv.h"
#include "active_jammer_localization/evaluation/report.h"
#include "active_jammer_localization/evaluation/summary.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
/** The table of Table 1 at iteration 30 as well: the paper's Fig. 3 iteration. */
constexpr int kSecondTableIteration = 30;

std::ofstream openForWriting(const std::string& path)
{
  std::ofstream o(path);
  if (!o)
    throw std::runtime_error(path + ": cannot write");
  return o;
}
}  // namespace

std::vector<IterationRow> canonicalRows(const std::vector<IterationRow>& rows_in)
{
  const RunOrder order(rows_in);
  std::vector<IterationRow> rows = rows_in;
  auto key = [&](const IterationRow& r) {
    return std::make_tuple(order.scenario(r.scenario), order.method(r.method), r.trial, r.iteration);
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const IterationRow& a, const IterationRow& b) { return key(a) < key(b); });
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (key(rows[i]) == key(rows[i - 1]))
      throw cli::UsageError("duplicate row for scenario " + rows[i].scenario + ", method " + rows[i].method +
                            ", trial " + std::to_string(rows[i].trial) + ", iteration " +
                            std::to_string(rows[i].iteration) + " (the same shard merged twice?)");
  return rows;
}

void writeResults(const std::string& out_dir, const std::vector<IterationRow>& rows_in)
{
  std::filesystem::create_directories(out_dir);
  const RunOrder order(rows_in);
  const std::vector<IterationRow> rows = canonicalRows(rows_in);
  {
    std::ofstream o = openForWriting(out_dir + "/iterations.csv");
    writeIterations(o, rows);
  }
  const Summary summary = summarize(rows, order);
  {
    std::ofstream o = openForWriting(out_dir + "/summary.csv");
    writeSummaryCsv(o, summary, order);
  }
  int last = 0;
  std::set<int> trials;
  for (const IterationRow& r : rows)
  {
    last = std::max(last, r.iteration);
    trials.insert(r.trial);
  }
  {
    std::ofstream o = openForWriting(out_dir + "/table.md");
    writeTable(o, summary, order, last, static_cast<int>(trials.size()));
    if (last > kSecondTableIteration)
    {
      o << "\n";
      writeTable(o, summary, order, kSecondTableIteration, static_cast<int>(trials.size()));
    }
    if (hasSetColumns(rows))
    {
      o << "\n";
      writeSetTable(o, rows, summary, order, last, static_cast<int>(trials.size()));
      if (last > kSecondTableIteration)
      {
        o << "\n";
        writeSetTable(o, rows, summary, order, kSecondTableIteration, static_cast<int>(trials.size()));
      }
      o << "\n";
      writeFirstFound(o, rows, order);
    }
  }
  if (isKappaSweep(order))
  {
    std::ofstream o = openForWriting(out_dir + "/kappa_sweep.csv");
    writeKappaSweepCsv(o, summary, order, last);
  }
}

}  // namespace evaluation
}  // namespace active_jammer_localization
