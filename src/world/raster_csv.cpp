// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/raster_csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace world
{
namespace
{
std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos)
    return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what)
{
  throw ScenarioError(path + ":" + std::to_string(line) + ": " + what);
}
}  // namespace

std::vector<double> readRasterCsv(const std::string& path, const GridGeometry& geometry,
                                  const std::string& value_column, bool allow_nan)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path + ": cannot open raster file");
  // One read + in-place parsing: a 500 m x 500 m grid at 2 m is 62 500 rows, large maps reach 10^6.
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  const std::size_t n = geometry.cellCount();
  std::vector<double> values;
  values.reserve(std::min(n, text.size() / 6));  // a row has at least "x,y,v\n"
  const std::string expected_header = "x,y," + value_column;
  // Cell centres are checked to 1e-3 m, plus a relative slack for large (UTM-like) coordinates.
  const double tol_x = 1e-3 + 1e-9 * (std::abs(geometry.origin_x) + geometry.width());
  const double tol_y = 1e-3 + 1e-9 * (std::abs(geometry.origin_y) + geometry.height());

  std::size_t pos = 0;
  std::size_t line_no = 0;
  bool header_seen = false;
  while (pos < text.size())
  {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!header_seen)
    {
      std::string header;
      for (char c : line)
        if (c != ' ' && c != '\t')
          header.push_back(c);
      if (header.size() >= 3 && static_cast<unsigned char>(header[0]) == 0xEF)
        header = header.substr(3);  // UTF-8 byte-order mark
      if (header != expected_header)
        fail(path, line_no, "bad header '" + line + "', expected '" + expected_header + "'");
      header_seen = true;
      continue;
    }
    if (trim(line).empty())
      continue;  // blank lines (e.g. a trailing one) carry no cell
    if (values.size() == n)
      fail(path, line_no, "more rows than the " + std::to_string(n) + " cells of grid.size");

    double field[3];
    const char* p = line.c_str();
    for (int c = 0; c < 3; ++c)
    {
      while (*p == ' ' || *p == '\t')
        ++p;
      char* q = nullptr;
      errno = 0;
      field[c] = std::strtod(p, &q);
      if (q == p)
        fail(path, line_no, "column " + std::to_string(c + 1) + " is not a number in '" + line + "'");
      p = q;
      while (*p == ' ' || *p == '\t')
        ++p;
      if (c < 2)
      {
        if (*p != ',')
          fail(path, line_no, "expected 3 comma-separated columns in '" + line + "'");
        ++p;
      }
    }
    if (*p != '\0')
      fail(path, line_no, "expected 3 columns, found extra text in '" + line + "'");

    const Cell cell = geometry.cellOfLinear(values.size());
    if (!std::isfinite(field[0]) || !std::isfinite(field[1]) ||
        std::abs(field[0] - geometry.centerX(cell.i)) > tol_x || std::abs(field[1] - geometry.centerY(cell.j)) > tol_y)
    {
      std::ostringstream os;
      os.precision(10);
      os << "x,y = " << field[0] << "," << field[1] << " is not the centre of cell (i=" << cell.i << ", j=" << cell.j
         << ") = " << geometry.centerX(cell.i) << "," << geometry.centerY(cell.j)
         << " (rows must be j outer, i inner; grid.origin/resolution/size must match)";
      fail(path, line_no, os.str());
    }
    if (std::isnan(field[2]) && !allow_nan)
      fail(path, line_no, "NaN " + value_column + " is not allowed");
    if (std::isinf(field[2]))
      fail(path, line_no, "infinite " + value_column);
    values.push_back(field[2]);
  }
  if (!header_seen)
    fail(path, 1, "empty file, expected header '" + expected_header + "'");
  if (values.size() != n)
    fail(path, line_no, "has " + std::to_string(values.size()) + " rows, grid.size needs " + std::to_string(n) +
                            " (" + std::to_string(geometry.nx) + " x " + std::to_string(geometry.ny) + ")");
  return values;
}

void writeRasterCsv(const std::string& path, const GridGeometry& geometry, const std::string& value_column,
                    const std::vector<double>& values)
{
  if (values.size() != geometry.cellCount())
    throw ScenarioError(path + ": " + std::to_string(values.size()) + " values for " +
                        std::to_string(geometry.cellCount()) + " cells");
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr)
    throw ScenarioError(path + ": cannot write raster file");
  std::fprintf(f, "x,y,%s\n", value_column.c_str());
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    const Cell c = geometry.cellOfLinear(k);
    if (std::isnan(values[k]))
      std::fprintf(f, "%.4f,%.4f,nan\n", geometry.centerX(c.i), geometry.centerY(c.j));
    else
      std::fprintf(f, "%.4f,%.4f,%.6g\n", geometry.centerX(c.i), geometry.centerY(c.j), values[k]);
  }
  if (std::fclose(f) != 0)
    throw ScenarioError(path + ": write failed");
}

}  // namespace world
}  // namespace active_jammer_localization
