// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/reading_log.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace active_jammer_localization
{
namespace
{
constexpr const char* kHeader =
    "# ajl-reading-log/2\n# event,time_s,x_m,y_m,rss_dbm,variance_db2 (R) | U,readings_ingested | X\n";

double parseDouble(const std::string& s, const std::string& where)
{
  if (s == "nan" || s == "-nan" || s == "NaN")
    return std::numeric_limits<double>::quiet_NaN();
  // strtod, not stod: stod throws on the ERANGE of a denormal, which format() writes (%.17g) and must read back.
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || (errno == ERANGE && std::isinf(v)))
    throw std::runtime_error(where + ": '" + s + "' is not a number");
  return v;
}
/** @brief Shorten the file to its last newline; @return the bytes removed. */
std::size_t cutIncompleteLastLine(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    return 0;  // open() reports the error
  const std::streamoff size = in.tellg();
  std::streamoff keep = size;
  char c = '\n';
  while (keep > 0)
  {
    in.seekg(keep - 1);
    if (!in.get(c) || c == '\n')
      break;
    --keep;
  }
  in.close();
  if (keep == size)
    return 0;
  std::error_code ec;
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(keep), ec);
  if (ec)
    throw std::runtime_error("reading log " + path + ": cannot cut its incomplete last line: " + ec.message());
  return static_cast<std::size_t>(size - keep);
}
}  // namespace

ReadingLog::~ReadingLog()
{
  close();
}

std::size_t ReadingLog::open(const std::string& path)
{
  close();
  namespace fs = std::filesystem;
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path())
    fs::create_directories(p.parent_path(), ec);
  const bool fresh = !fs::exists(p, ec) || fs::file_size(p, ec) == 0;
  const std::size_t cut = fresh ? 0 : cutIncompleteLastLine(path);
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr)
    throw std::runtime_error("reading log " + path + ": cannot open for appending: " + std::strerror(errno));
  path_ = path;
  if (fresh)
  {
    std::fputs(kHeader, file_);
    std::fflush(file_);
  }
  return cut;
}

void ReadingLog::close()
{
  if (file_ != nullptr)
    std::fclose(file_);
  file_ = nullptr;
}

std::string ReadingLog::format(const LogEvent& e)
{
  switch (e.type)
  {
    case LogEvent::Type::kUpdate:
      return e.count < 0 ? std::string("U") : "U," + std::to_string(e.count);
    case LogEvent::Type::kReset:
      return "X";
    case LogEvent::Type::kReading:
      break;
  }
  char buf[256];
  const auto& r = e.reading;
  std::snprintf(buf, sizeof(buf), "R,%.17g,%.17g,%.17g,%.17g,%.17g", r.time, r.x, r.y, r.rss_dbm, r.variance);
  return buf;
}

bool ReadingLog::append(const LogEvent& event)
{
  if (file_ == nullptr)
    return false;
  const std::string line = format(event) + "\n";
  const bool written = std::fputs(line.c_str(), file_) >= 0;
  return std::fflush(file_) == 0 && written;  // flushed: never lose an accepted reading to a crash
}

LogContents ReadingLog::read(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("reading log " + path + ": cannot open");
  LogContents out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line))
  {
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno);
    if (in.eof() && !line.empty())
    {
      // getline() hit the end before a newline: the writer died mid-line (every event is written with its newline).
      out.truncated_tail = where + ": incomplete last line '" + line.substr(0, 60) + "' skipped";
      break;
    }
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    if (line[0] == '#')
    {
      std::istringstream ss(line.substr(1));
      std::string tag, key, value;
      ss >> tag >> key;
      std::getline(ss >> std::ws, value);
      if (tag == "state" && !key.empty())
        out.state[key] = value;
      continue;
    }
    LogEvent e;
    if (line == "U")
      e.type = LogEvent::Type::kUpdate;
    else if (line.rfind("U,", 0) == 0)
    {
      e.type = LogEvent::Type::kUpdate;
      const double n = parseDouble(line.substr(2), where);
      if (!(n >= 0.0) || n != std::floor(n))
        throw std::runtime_error(where + ": an update mark needs a reading count >= 0, got '" + line.substr(2) + "'");
      e.count = static_cast<long>(n);
    }
    else if (line == "X")
      e.type = LogEvent::Type::kReset;
    else if (line.rfind("R,", 0) == 0)
    {
      std::vector<std::string> f;
      std::stringstream ss(line.substr(2));
      std::string item;
      while (std::getline(ss, item, ','))
        f.push_back(item);
      if (f.size() != 5)
        throw std::runtime_error(where + ": a reading needs 5 fields (time_s,x_m,y_m,rss_dbm,variance_db2), got " +
                                 std::to_string(f.size()));
      e.reading.time = parseDouble(f[0], where);
      e.reading.x = parseDouble(f[1], where);
      e.reading.y = parseDouble(f[2], where);
      e.reading.rss_dbm = parseDouble(f[3], where);
      e.reading.variance = parseDouble(f[4], where);
    }
    else
      throw std::runtime_error(where + ": unknown event '" + line.substr(0, 40) + "' (expected R,..., U or X)");
    out.events.push_back(e);
  }
  return out;
}

void ReadingLog::write(const std::string& path, const std::vector<LogEvent>& events,
                       const std::map<std::string, std::string>& state)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::path(path).has_parent_path())
    fs::create_directories(fs::path(path).parent_path(), ec);
  // Write next to the target and rename, so a crash never leaves a half-written save file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out)
      throw std::runtime_error("save file " + path + ": cannot write " + tmp);
    out << kHeader;
    for (const auto& kv : state)
      out << "# state " << kv.first << ' ' << kv.second << '\n';
    for (const LogEvent& e : events)
      out << format(e) << '\n';
    if (!out.flush())
      throw std::runtime_error("save file " + path + ": write failed");
  }
  fs::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("save file " + path + ": cannot rename " + tmp + ": " + ec.message());
}

std::vector<LogEvent> ReadingLog::sinceLastReset(const std::vector<LogEvent>& events)
{
  std::size_t start = 0;
  for (std::size_t k = 0; k < events.size(); ++k)
    if (events[k].type == LogEvent::Type::kReset)
      start = k + 1;
  return std::vector<LogEvent>(events.begin() + static_cast<std::ptrdiff_t>(start), events.end());
}

}  // namespace active_jammer_localization
