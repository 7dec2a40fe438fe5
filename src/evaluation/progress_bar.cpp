// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/progress_bar.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace active_jammer_localization
{
namespace evaluation
{
namespace
{
constexpr int kWidth = 30;
}  // namespace

std::string formatDuration(double s)
{
  if (!std::isfinite(s) || s < 0)
    return "--";
  const long t = static_cast<long>(std::lround(s));
  std::ostringstream o;
  if (t >= 3600)
    o << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else
    o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

ProgressBar::ProgressBar(std::ostream& log, std::size_t total, bool enabled, bool terminal)
  : log_(log)
  , total_(total)
  , enabled_(enabled)
  , terminal_(terminal)
  , start_(std::chrono::steady_clock::now())
  , last_print_(start_ - std::chrono::seconds(10))  // the first finished task prints at once
{
}

void ProgressBar::advance()
{
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!enabled_)
    return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (terminal_ ? 0.5 : 10.0) || done_ == total_)
  {
    last_print_ = now;
    print(done_ == total_);
  }
}

std::size_t ProgressBar::done() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void ProgressBar::print(bool last)
{
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)
                               : std::numeric_limits<double>::quiet_NaN();
  const int fill = total_ > 0 ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  log_ << (terminal_ ? "\r" : "") << "[" << std::string(fill, '=') << std::string(kWidth - fill, ' ') << "] " << done_
       << "/" << total_ << " trials, " << formatDuration(elapsed) << " elapsed, ETA " << formatDuration(eta)
       << (terminal_ && !last ? "" : "\n") << std::flush;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
