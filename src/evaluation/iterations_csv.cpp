// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/iterations_csv.h"

#include <fstream>
#include <sstream>

#include "active_jammer_localization/cli/command_line.h"

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
std::vector<std::string> fields(const std::string& line)
{
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ','))
    f.push_back(c);
  return f;
}
}  // namespace

void writeIterations(std::ostream& out, const std::vector<IterationRow>& rows)
{
  const std::vector<IterationColumn>& columns = iterationColumns();
  out << iterationsHeader() << "\n";
  for (const IterationRow& r : rows)
  {
    for (std::size_t c = 0; c < columns.size(); ++c)
      out << (c ? "," : "") << columns[c].write(r);
    out << "\n";
  }
}

std::vector<IterationRow> readIterations(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw cli::UsageError(path + ": cannot read");
  std::string line;
  if (!std::getline(in, line))
    throw cli::UsageError(path + ":1: empty file");
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  const std::vector<std::string> header = fields(line);
  // (column, position in the file) for every known column the file has.
  std::vector<std::pair<const IterationColumn*, std::size_t>> present;
  for (const IterationColumn& c : iterationColumns())
  {
    std::size_t at = header.size();
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == c.name)
        at = i;
    if (at < header.size())
      present.emplace_back(&c, at);
    else if (c.required)
      throw cli::UsageError(path + ":1: missing column '" + c.name + "'");
  }
  std::vector<IterationRow> rows;
  int lineno = 1;
  while (std::getline(in, line))
  {
    ++lineno;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    const std::vector<std::string> f = fields(line);
    const std::string where = path + ":" + std::to_string(lineno);
    if (f.size() != header.size())
      throw cli::UsageError(where + ": expected " + std::to_string(header.size()) + " columns, got " +
                            std::to_string(f.size()));
    IterationRow r;
    for (const auto& p : present)
      p.first->read(r, f[p.second], where + " column " + p.first->name);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
