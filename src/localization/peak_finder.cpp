// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/peak_finder.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace active_jammer_localization
{
namespace localization
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int findRoot(std::vector<int>& parent, int k)
{
  while (parent[k] != k)
  {
    parent[k] = parent[parent[k]];  // path halving
    k = parent[k];
  }
  return k;
}

/** P(f > threshold) for f ~ N(mu, sigma^2); a step at sigma = 0. */
double probabilityAbove(double mu, double sigma, double threshold)
{
  if (!(sigma > 0.0))
    return mu > threshold ? 1.0 : 0.0;
  return 0.5 * std::erfc(-(mu - threshold) / (sigma * std::sqrt(2.0)));
}
}  // namespace

CredibleRegion credibleRegion(const world::FeasibleSet& F, const world::GridGeometry& g, const Eigen::VectorXd& mean,
                              const Eigen::VectorXd& variance, double beta, double centre_x, double centre_y,
                              const std::vector<int>* basin, int label)
{
  CredibleRegion out;
  if (variance.size() != mean.size() || mean.size() == 0)
    return out;
  const Eigen::ArrayXd sigma = variance.array().sqrt();
  auto member = [&](Eigen::Index k) { return basin == nullptr || (*basin)[static_cast<std::size_t>(k)] == label; };
  double lcb_max = -std::numeric_limits<double>::infinity();
  if (basin == nullptr)
    lcb_max = (mean.array() - beta * sigma).maxCoeff();
  else
    for (Eigen::Index k = 0; k < mean.size(); ++k)
      if (member(k))
        lcb_max = std::max(lcb_max, mean[k] - beta * sigma[k]);
  double radius = 0.0, max_sigma = 0.0;
  for (Eigen::Index k = 0; k < mean.size(); ++k)
  {
    if (!member(k) || mean[k] + beta * sigma[k] < lcb_max)
      continue;
    out.cells.push_back(static_cast<int>(k));
    const world::Cell& c = F.cell(static_cast<std::size_t>(k));
    radius = std::max(radius, std::hypot(g.centerX(c.i) - centre_x, g.centerY(c.j) - centre_y));
    max_sigma = std::max(max_sigma, sigma[k]);
  }
  out.radius_m = radius;
  out.max_sigma_db = max_sigma;
  return out;
}

PeakFinder::PeakFinder(const world::FeasibleSet& F, const world::GridGeometry& geometry, const PeakParams& params,
                       std::optional<double> floor_dbm)
  : F_(F), g_(geometry), params_(params), floor_(floor_dbm)
{
  validate(params_);
}

void PeakFinder::validate(const PeakParams& p)
{
  auto require = [](bool ok, const std::string& what) {
    if (!ok)
      throw std::invalid_argument("invalid localizer parameter: " + what);
  };
  require(p.max_jammers >= 1, "max_jammers must be >= 1");
  require(std::isfinite(p.peak_prominence_db) && p.peak_prominence_db >= 0.0,
          "peak_prominence_db must be finite and >= 0");
  require(std::isfinite(p.peak_floor_margin_db) && p.peak_floor_margin_db >= 0.0,
          "peak_floor_margin_db must be finite and >= 0");
  require(std::isfinite(p.lobe_ref_distance_m) && p.lobe_ref_distance_m > 0.0,
          "lobe_ref_distance_m must be finite and > 0");
  require(std::isfinite(p.lobe_margin_db), "lobe_margin_db must be finite");
}

double PeakFinder::floorLevel() const
{
  return floor_ ? *floor_ + params_.peak_floor_margin_db : -std::numeric_limits<double>::infinity();
}

double PeakFinder::lobeLevel(const JammerEstimate& s, double x, double y) const
{
  const double r0 = params_.lobe_ref_distance_m;
  const double d = std::hypot(x - s.boe.x, y - s.boe.y);
  return s.peak_dbm - 20.0 * std::log10(std::max(d, r0) / r0) + params_.lobe_margin_db;
}

double PeakFinder::testLevel(const std::vector<const JammerEstimate*>& found, double x, double y) const
{
  double level = floorLevel();
  for (const JammerEstimate* s : found)
    level = std::max(level, lobeLevel(*s, x, y));
  return level;
}

Estimate PeakFinder::cellEstimate(const world::Cell& c) const
{
  Estimate e;
  e.valid = true;
  e.cell = c;
  e.x = g_.centerX(c.i);
  e.y = g_.centerY(c.j);
  return e;
}

PeakFinder::Peaks PeakFinder::peaks(const Eigen::VectorXd& mean) const
{
  const int n = static_cast<int>(F_.size());
  Peaks out;
  if (mean.size() != n)
    return out;
  // Flood from the top: cells in descending mean (ties: lower F index first, so the first is meanArgmax's cell).
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    if (std::isfinite(mean[k]))
      order.push_back(k);
  if (order.empty())
    return out;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return mean[a] > mean[b] || (mean[a] == mean[b] && a < b); });
  std::vector<int> rank(static_cast<std::size_t>(n), -1);
  for (std::size_t r = 0; r < order.size(); ++r)
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);

  std::vector<int> parent(static_cast<std::size_t>(n), -1);  // union-find over the flooded cells; -1 = not yet
  std::vector<int> comp_peak(static_cast<std::size_t>(n), -1);  // per root: its component's peak
  std::vector<int> owner(static_cast<std::size_t>(n), -1);      // the peak whose component a cell joined
  std::vector<int> merged_into(static_cast<std::size_t>(n), -1);  // per peak: the higher peak it merged into
  std::vector<double> saddle(static_cast<std::size_t>(n), kNaN);  // per peak: mean at its saddle
  std::vector<int> roots;
  roots.reserve(8);
  const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (int k : order)
  {
    const world::Cell c = F_.cell(static_cast<std::size_t>(k));
    roots.clear();
    for (int d = 0; d < 8; ++d)
    {
      // No corner cutting: a diagonal neighbour only through two cells of F.
      if (d >= 4 && (!F_.contains(world::Cell{c.i + di[d], c.j}) || !F_.contains(world::Cell{c.i, c.j + dj[d]})))
        continue;
      const int nb = F_.indexOf(world::Cell{c.i + di[d], c.j + dj[d]});
      if (nb < 0 || parent[static_cast<std::size_t>(nb)] < 0)
        continue;
      const int r = findRoot(parent, nb);
      if (std::find(roots.begin(), roots.end(), r) == roots.end())
        roots.push_back(r);
    }
    if (roots.empty())
    {
      parent[static_cast<std::size_t>(k)] = k;
      comp_peak[static_cast<std::size_t>(k)] = k;
      owner[static_cast<std::size_t>(k)] = k;
      continue;
    }
    int best = roots[0];
    for (int r : roots)
      if (rank[comp_peak[r]] < rank[comp_peak[best]])
        best = r;
    for (int r : roots)
    {
      if (r == best)
        continue;
      // k is the highest cell joining the two: the lower peak's saddle.
      merged_into[comp_peak[r]] = comp_peak[best];
      saddle[comp_peak[r]] = mean[k];
      parent[static_cast<std::size_t>(r)] = best;
    }
    parent[static_cast<std::size_t>(k)] = best;
    owner[static_cast<std::size_t>(k)] = comp_peak[best];
  }
  // Peaks never merged (one per part of F): the saddle is the lowest cell of their part (flooded last).
  std::vector<double> lowest(static_cast<std::size_t>(n), kNaN);
  for (int k : order)
    lowest[static_cast<std::size_t>(findRoot(parent, k))] = mean[k];
  std::vector<int> candidate_of(static_cast<std::size_t>(n), -1);  // per peak: its index in out.peak
  for (int k : order)
  {
    if (owner[static_cast<std::size_t>(k)] != k)
      continue;  // not a peak
    if (merged_into[static_cast<std::size_t>(k)] < 0)
      saddle[static_cast<std::size_t>(k)] = lowest[static_cast<std::size_t>(findRoot(parent, k))];
    const double prominence = mean[k] - saddle[static_cast<std::size_t>(k)];
    if (k != order.front() && !(prominence >= params_.peak_prominence_db))
      continue;
    candidate_of[static_cast<std::size_t>(k)] = static_cast<int>(out.peak.size());
    out.peak.push_back(k);
    out.prominence_db.push_back(prominence);
    out.saddle_dbm.push_back(saddle[static_cast<std::size_t>(k)]);
  }
  // A cell belongs to the first candidate up the chain of merges from the peak it joined.
  std::vector<int> resolved(static_cast<std::size_t>(n), -2);
  auto resolve = [&](int peak) {
    int p = peak;
    while (p >= 0 && candidate_of[static_cast<std::size_t>(p)] < 0 && resolved[static_cast<std::size_t>(p)] == -2)
      p = merged_into[static_cast<std::size_t>(p)];
    int result = -1;
    if (p >= 0)
      result = candidate_of[static_cast<std::size_t>(p)] >= 0 ? candidate_of[static_cast<std::size_t>(p)]
                                                             : resolved[static_cast<std::size_t>(p)];
    for (int q = peak; q >= 0 && q != p; q = merged_into[static_cast<std::size_t>(q)])
      resolved[static_cast<std::size_t>(q)] = result;
    return result;
  };
  out.basin.assign(static_cast<std::size_t>(n), -1);
  for (int k : order)
    out.basin[static_cast<std::size_t>(k)] = resolve(owner[static_cast<std::size_t>(k)]);
  return out;
}

std::vector<JammerEstimate> PeakFinder::find(const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                                             const std::vector<PeakReading>& readings, double region_beta) const
{
  std::vector<JammerEstimate> out;
  int best = -1;
  for (std::size_t r = 0; r < readings.size(); ++r)
    if (std::isfinite(readings[r].rss_dbm) && (best < 0 || readings[r].rss_dbm > readings[best].rss_dbm))
      best = static_cast<int>(r);
  if (best < 0)
    return out;
  const double floor_level = floorLevel();
  // Every reading at the floor: no jammer (checked first: it saves the flooding).
  if (!(readings[best].rss_dbm >= floor_level))
    return out;
  const Peaks P = peaks(mean);
  if (P.peak.empty())
    return out;
  const bool with_variance = variance.size() == mean.size();
  auto confidence = [&](std::size_t c) {
    if (!with_variance)
      return kNaN;
    const int k = P.peak[c];
    return probabilityAbove(mean[k], std::sqrt(std::max(variance[k], 0.0)), std::max(P.saddle_dbm[c], floor_level));
  };

  // The best reading of every candidate's basin.
  std::vector<int> basin_best(P.peak.size(), -1);
  for (std::size_t r = 0; r < readings.size(); ++r)
  {
    const int k = F_.indexOf(readings[r].cell);
    if (k < 0 || !std::isfinite(readings[r].rss_dbm))
      continue;
    const int c = P.basin[static_cast<std::size_t>(k)];
    if (c >= 0 && (basin_best[c] < 0 || readings[r].rss_dbm > readings[basin_best[c]].rss_dbm))
      basin_best[c] = static_cast<int>(r);
  }
  // The first estimate: the best reading (the BOE) with the peak of its own basin. That is the paper's estimate
  // (mean argmax, global credible region) when the best reading lies in the global maximum's basin; when it does
  // not, pairing it with the argmax would join two jammers into one estimate and hide the argmax's jammer.
  const int best_cell = F_.indexOf(readings[best].cell);
  std::size_t first = 0;
  if (best_cell >= 0 && P.basin[static_cast<std::size_t>(best_cell)] >= 0)
    first = static_cast<std::size_t>(P.basin[static_cast<std::size_t>(best_cell)]);
  JammerEstimate top;
  top.boe = cellEstimate(readings[best].cell);
  top.sme = cellEstimate(F_.cell(static_cast<std::size_t>(P.peak[first])));
  top.peak_dbm = readings[best].rss_dbm;
  top.prominence_db = P.prominence_db[first];
  // Candidate 0 is the global maximum: its region is the global one (no basin restriction).
  top.region_radius_m = credibleRegion(F_, g_, mean, variance, region_beta, top.sme.x, top.sme.y,
                                       first == 0 ? nullptr : &P.basin, static_cast<int>(first))
                            .radius_m;
  top.confidence = confidence(first);
  out.push_back(top);

  std::vector<std::size_t> others;
  for (std::size_t c = 0; c < P.peak.size(); ++c)
    if (c != first && basin_best[c] >= 0 && basin_best[c] != best)  // the best reading is the first estimate's
      others.push_back(c);
  std::stable_sort(others.begin(), others.end(), [&](std::size_t a, std::size_t b) {
    return readings[basin_best[a]].rss_dbm > readings[basin_best[b]].rss_dbm;
  });
  for (std::size_t c : others)
  {
    if (static_cast<int>(out.size()) >= params_.max_jammers)
      break;
    const PeakReading& reading = readings[basin_best[c]];
    if (!(reading.rss_dbm >= floor_level))
      continue;
    JammerEstimate e;
    e.boe = cellEstimate(reading.cell);
    // A lobe of a stronger estimate: not above its free-space envelope by more than the margin.
    bool lobe = false;
    for (const JammerEstimate& s : out)
    {
      if (reading.rss_dbm <= lobeLevel(s, e.boe.x, e.boe.y))
      {
        lobe = true;
        break;
      }
    }
    if (lobe)
      continue;
    e.sme = cellEstimate(F_.cell(static_cast<std::size_t>(P.peak[c])));
    e.peak_dbm = reading.rss_dbm;
    e.prominence_db = P.prominence_db[c];
    e.region_radius_m =
        credibleRegion(F_, g_, mean, variance, region_beta, e.sme.x, e.sme.y, &P.basin, static_cast<int>(c)).radius_m;
    e.confidence = confidence(c);
    out.push_back(e);
  }
  return out;
}

}  // namespace localization
}  // namespace active_jammer_localization
