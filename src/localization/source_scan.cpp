// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/source_scan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace active_jammer_localization
{
namespace localization
{
namespace
{
constexpr double kFitRadius = 150.0;     // [m] readings that fit a source's envelope
constexpr double kNlosDrop = 6.0;        // [dB] below the line: blocked, left out of the next fit
constexpr int kFitIterations = 10;       // refits after leaving the blocked readings out
constexpr double kMinExponent = 1.0;     // a street canyon guides the wave, but not without loss
constexpr double kMaxExponent = 4.0;
constexpr double kExcessSeed = 3.0;      // [dB] a reading this far above the envelopes seeds candidates ...
constexpr double kCandidateRadius = 50.0;  // [m] ... within this distance
constexpr double kReadRadius = 150.0;    // [m] readings farther from a candidate are left out of its sum
constexpr double kPowerSpan = 30.0;      // [dB] powers tried above the lobe test at the candidate

struct Point
{
  double x, y, v;
};

double linear(double dbm) { return std::pow(10.0, dbm / 10.0); }
}  // namespace

SourceScan::SourceScan(const world::FeasibleSet& F, const world::GridGeometry& geometry, const PeakFinder& peaks,
                       std::optional<double> floor_dbm)
  : F_(F), g_(geometry), peaks_(peaks), floor_(floor_dbm)
{
}

double SourceScan::envelopeAt(const SourceEnvelope& e, double x, double y) const
{
  const double r0 = peaks_.params().lobe_ref_distance_m;
  return e.power_dbm - 10.0 * e.exponent * std::log10(std::max(std::hypot(x - e.x, y - e.y), r0) / r0);
}

SourceEnvelope SourceScan::fitEnvelope(double x, double y, double peak_dbm,
                                       const std::vector<PeakReading>& readings) const
{
  const double r0 = peaks_.params().lobe_ref_distance_m;
  const double level = peaks_.floorLevel();
  SourceEnvelope e{x, y, peak_dbm, 2.0};  // free space through the best reading until the readings say more
  std::vector<double> lx, ly;
  for (const PeakReading& r : readings)
  {
    const double d = std::hypot(g_.centerX(r.cell.i) - x, g_.centerY(r.cell.j) - y);
    if (std::isfinite(r.rss_dbm) && d <= kFitRadius && r.rss_dbm > level)
    {
      lx.push_back(10.0 * std::log10(std::max(d, r0) / r0));
      ly.push_back(r.rss_dbm);
    }
  }
  std::vector<bool> use(lx.size(), true);
  for (int it = 0; it < kFitIterations; ++it)
  {
    double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    for (std::size_t k = 0; k < lx.size(); ++k)
      if (use[k])
      {
        n += 1.0;
        sx += lx[k];
        sy += ly[k];
        sxx += lx[k] * lx[k];
        sxy += lx[k] * ly[k];
      }
    const double spread = n * sxx - sx * sx;
    if (n < 3.0 || !(spread > 1e-9 * std::max(1.0, n * sxx)))
      return e;  // too few readings, or all at one distance: no line through them
    const double slope = (n * sxy - sx * sy) / spread;  // = -exponent
    SourceEnvelope fit{x, y, (sy - slope * sx) / n, std::clamp(-slope, kMinExponent, kMaxExponent)};
    e = fit;
    for (std::size_t k = 0; k < lx.size(); ++k)
      use[k] = ly[k] > e.power_dbm - e.exponent * lx[k] - kNlosDrop;
  }
  return e;
}

SourceCandidate SourceScan::best(const std::vector<PeakReading>& readings,
                                 const std::vector<const JammerEstimate*>& found, const Eigen::VectorXd& test_level,
                                 const std::function<bool(int)>& candidate) const
{
  if (test_level.size() != static_cast<Eigen::Index>(F_.size()))
    throw std::invalid_argument("SourceScan::best: test_level has " + std::to_string(test_level.size()) +
                                " values for " + std::to_string(F_.size()) + " cells");
  SourceCandidate out;
  if (found.empty())
    return out;
  // One value per cell (the mean in dB): path sensing reads a cell many times.
  std::unordered_map<std::uint64_t, std::size_t> index_of;
  std::vector<PeakReading> merged;
  std::vector<int> count;
  for (const PeakReading& r : readings)
  {
    if (!std::isfinite(r.rss_dbm))
      continue;
    const std::uint64_t key = (std::uint64_t{static_cast<std::uint32_t>(r.cell.i)} << 32) |
                              static_cast<std::uint32_t>(r.cell.j);
    const auto it = index_of.emplace(key, merged.size());
    if (it.second)
    {
      merged.push_back(r);
      count.push_back(1);
    }
    else
    {
      merged[it.first->second].rss_dbm += r.rss_dbm;
      ++count[it.first->second];
    }
  }
  for (std::size_t k = 0; k < merged.size(); ++k)
    merged[k].rss_dbm /= count[k];

  std::vector<SourceEnvelope> envelopes;
  for (const JammerEstimate* e : found)
    envelopes.push_back(fitEnvelope(e->boe.x, e->boe.y, e->peak_dbm, merged));
  // Each reading's excess over the envelopes (linear sum with the floor), and the baseline in mW.
  const double floor_mw = floor_ ? linear(*floor_) : 0.0;
  std::vector<Point> pts;
  std::vector<double> base_mw, excess;
  for (const PeakReading& r : merged)
  {
    const double x = g_.centerX(r.cell.i), y = g_.centerY(r.cell.j);
    double mw = floor_mw;
    for (const SourceEnvelope& e : envelopes)
      mw += linear(envelopeAt(e, x, y));
    if (!(mw > 0.0))
      continue;
    pts.push_back(Point{x, y, r.rss_dbm});
    base_mw.push_back(mw);
    excess.push_back(std::max(r.rss_dbm - 10.0 * std::log10(mw), 0.0));
  }
  if (pts.empty())
    return out;

  // Candidate cells: near a reading that stands above the envelopes.
  const double res = g_.resolution;
  const int reach = static_cast<int>(std::ceil(kCandidateRadius / res));
  std::vector<char> seeded(F_.size(), 0);
  for (std::size_t r = 0; r < pts.size(); ++r)
  {
    if (excess[r] <= kExcessSeed)
      continue;
    const world::Cell c = g_.cellAt(pts[r].x, pts[r].y);
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di)
      {
        if (std::hypot(di * res, dj * res) > kCandidateRadius)
          continue;
        const int k = F_.indexOf(world::Cell{c.i + di, c.j + dj});
        if (k >= 0)
          seeded[static_cast<std::size_t>(k)] = 1;
      }
  }
  const double r0 = peaks_.params().lobe_ref_distance_m;
  // The gain of one more source at cell k, its power tried from the test level upwards in steps of step_db.
  std::vector<double> a, ex;  // per near reading: path gain / baseline, excess (reused: thousands of candidates)
  auto evaluate = [&](int k, double step_db, SourceCandidate& best) {
    const double level = test_level[k];
    if (!std::isfinite(level))
      return;
    const world::Cell& c = F_.cell(static_cast<std::size_t>(k));
    const double x = g_.centerX(c.i), y = g_.centerY(c.j);
    a.clear();
    ex.clear();
    for (std::size_t r = 0; r < pts.size(); ++r)
    {
      const double d = std::hypot(pts[r].x - x, pts[r].y - y);
      if (d > kReadRadius)
        continue;
      a.push_back(std::pow(std::max(d, r0) / r0, -2.0) / base_mw[r]);
      ex.push_back(excess[r]);
    }
    for (double p = level; p <= level + kPowerSpan + 1e-9; p += step_db)
    {
      const double q = linear(p);
      double gain = 0.0;
      // A bound on the gain at this and every higher power: each reading's rise only grows with the power, and
      // its term ex^2 - (ex - rise)^2 is at most ex^2, or its value now once the rise has passed ex. Summed in the
      // same order with the same operations, it bounds the computed gains too, so stopping changes no result.
      double bound = 0.0;
      for (std::size_t r = 0; r < a.size(); ++r)
      {
        const double rise = 10.0 * std::log10(1.0 + q * a[r]);
        const double term = ex[r] * ex[r] - (ex[r] - rise) * (ex[r] - rise);
        gain += term;
        bound += rise <= ex[r] ? ex[r] * ex[r] : term;
      }
      if (gain > best.gain_db2)
      {
        best.cell = k;
        best.gain_db2 = gain;
        best.power_dbm = p;
      }
      if (!(bound > best.gain_db2))
        return;
    }
  };
  // Coarse pass on every other cell, then the best one's neighbourhood at full resolution and 1 dB steps.
  SourceCandidate coarse;
  for (std::size_t k = 0; k < F_.size(); ++k)
  {
    const world::Cell& c = F_.cell(k);
    if (seeded[k] && (c.i % 2 == 0) && (c.j % 2 == 0) && candidate(static_cast<int>(k)))
      evaluate(static_cast<int>(k), 2.0, coarse);
  }
  if (coarse.cell < 0)
    return out;
  out = coarse;
  const world::Cell c0 = F_.cell(static_cast<std::size_t>(coarse.cell));
  for (int dj = -2; dj <= 2; ++dj)
    for (int di = -2; di <= 2; ++di)
    {
      const int k = F_.indexOf(world::Cell{c0.i + di, c0.j + dj});
      if (k >= 0 && candidate(k))
        evaluate(k, 1.0, out);
    }
  return out;
}

}  // namespace localization
}  // namespace active_jammer_localization
