// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/jammer_localizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "active_jammer_localization/acquisition/make_acquisition.h"
#include "active_jammer_localization/gp/constant_mean.h"
#include "active_jammer_localization/gp/bounded_gp_surrogate.h"
#include "active_jammer_localization/gp/elapsed.h"
#include "active_jammer_localization/gp/floor_readings.h"
#include "active_jammer_localization/gp/log_distance_mean.h"
#include "active_jammer_localization/gp/two_scale_se_kernel.h"
#include "active_jammer_localization/gp/zero_mean.h"
#include "active_jammer_localization/localization/mean_argmax.h"

namespace active_jammer_localization
{
namespace localization
{
namespace
{
using Clock = std::chrono::steady_clock;


gp::SurrogateParams surrogateParamsOf(const LocalizerParams& p, bool with_variance)
{
  gp::SurrogateParams s;
  s.refit = static_cast<const gp::RefitParams&>(p);  // the refit fields of LocalizerParams
  s.bounds = static_cast<const gp::ModelBounds&>(p);  // and its size bounds
  s.fit.seed = p.seed * 2654435761u + 17u;
  s.with_variance = with_variance;
  s.capacity = p.initial_readings + p.readings_per_iteration * p.iterations + 8;
  return s;
}

planning::StrategyParams strategyParamsOf(const LocalizerParams& p)
{
  planning::StrategyParams s;
  s.measurements = p.readings_per_iteration;
  s.budget_steps = p.budget_steps;
  s.lambda_len = p.lambda_len;
  s.lambda_info = p.lambda_info;
  s.connectivity = p.connectivity;
  return s;
}

const LocalizerParams& validated(const LocalizerParams& p)
{
  validate(p);
  return p;
}
}  // namespace

JammerLocalizer::JammerLocalizer(const world::WorldModel& world, const LocalizerParams& params,
                                 const world::Cell& start)
  : world_(world)
  , params_(validated(params))
  , features_(world.gpFeatures())
  , floor_(world.scenario().measurement.floor_dbm)
  , peak_finder_(world.feasibleSet(), world.geometry(), params_, floor_)
  , source_scan_(world.feasibleSet(), world.geometry(), peak_finder_, floor_)
  , strategy_rng_(params.seed * 2246822519u + 3u)
{
  const world::FeasibleSet& F = world_.feasibleSet();
  if (F.empty())
    throw std::invalid_argument("JammerLocalizer: the feasible set is empty");
  nominal_noise_ = params_.noise_variance_db2.value_or(world.scenario().measurement.noise_variance);
  strategy_ = planning::makeSamplingStrategy(params_.strategy, strategyParamsOf(params_));
  if (strategy_->needsAcquisition())
    acquisition_ = acquisition::makeAcquisition(params_.acquisition, params_.kappa, params_.seed);
  surrogate_ = std::make_unique<gp::BoundedGpSurrogate>(makeRegressor(), features_,
                                                        surrogateParamsOf(params_, strategy_->needsAcquisition()));
  addRobot(start);
  visits_.assign(F.size(), 0);
}

gp::GpRegressor JammerLocalizer::makeRegressor() const
{
  gp::KernelPtr kernel = std::make_unique<gp::TwoScaleSeKernel>();
  gp::MeanFunctionPtr mean;
  switch (params_.mean)
  {
    case MeanKind::Zero:
      mean = std::make_unique<gp::ZeroMean>();
      break;
    case MeanKind::Constant:
      mean = std::make_unique<gp::ConstantMean>();
      break;
    case MeanKind::LogDistance:
    {
      gp::LogDistanceMeanParams lp;
      lp.length_scale_m = world_.featureLengthScale();
      auto ld = std::make_unique<gp::LogDistanceMean>(lp);
      ld->setCandidatePoints(features_);
      mean = std::move(ld);
      break;
    }
  }
  return gp::GpRegressor(std::move(kernel), std::move(mean));
}

int JammerLocalizer::addRobot(const world::Cell& start)
{
  robots_.emplace_back();
  setAgentCell(start, robots() - 1);
  return robots() - 1;
}

const JammerLocalizer::Robot& JammerLocalizer::robotAt(int robot) const
{
  if (robot < 0 || robot >= robots())
    throw std::out_of_range("JammerLocalizer: robot " + std::to_string(robot) + " outside [0, " +
                            std::to_string(robots()) + ")");
  return robots_[static_cast<std::size_t>(robot)];
}

world::Cell JammerLocalizer::agentCell(int robot) const
{
  return world_.feasibleSet().cell(static_cast<std::size_t>(robotAt(robot).agent));
}

void JammerLocalizer::setAgentCell(const world::Cell& cell, int robot)
{
  robotAt(robot);
  const world::FeasibleSet& F = world_.feasibleSet();
  const int k = F.indexOf(cell);
  robots_[static_cast<std::size_t>(robot)].agent = k >= 0 ? k : F.nearestIndex(cell);
}

void JammerLocalizer::commit(const world::Cell& target, const std::vector<world::Cell>& reading_cells)
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const int t = F.indexOf(target);
  if (t >= 0)
    committed_targets_.push_back(t);
  std::vector<int> cells;
  for (const world::Cell& c : reading_cells)
  {
    const int k = F.indexOf(c);
    if (k >= 0)
      cells.push_back(k);
  }
  const std::size_t m = cells.size(), cap = static_cast<std::size_t>(params_.team_hallucinations);
  for (std::size_t i = 0; i < std::min(m, cap); ++i)  // evenly along the cells, the last one included
    hallucinated_.push_back(m <= cap ? cells[i] : cells[((i + 1) * m) / cap - 1]);
  team_variance_.resize(0);
}

void JammerLocalizer::clearCommitments()
{
  committed_targets_.clear();
  hallucinated_.clear();
  team_variance_.resize(0);
}

bool JammerLocalizer::isCommittedTarget(int k) const
{
  return std::find(committed_targets_.begin(), committed_targets_.end(), k) != committed_targets_.end();
}

const Eigen::VectorXd& JammerLocalizer::planningVariance() const
{
  return hallucinated_.empty() || team_variance_.size() == 0 ? posteriorVariance() : team_variance_;
}

ReadingStatus JammerLocalizer::addReading(const world::Reading& r)
{
  switch (world::checkReading(r, world_.geometry()))
  {
    case world::ReadingValidity::kNonFinite:
    case world::ReadingValidity::kBadVariance:
      ++counters_.rejected_nonfinite;
      return ReadingStatus::kRejectedNonFinite;
    case world::ReadingValidity::kOffMap:
      ++counters_.rejected_off_map;
      return ReadingStatus::kRejectedOffMap;
    case world::ReadingValidity::kValid:
      break;
  }
  const world::Cell c = world_.geometry().cellAt(r.x, r.y);
  if (!world_.feasibleSet().contains(c))
    ++counters_.outside_feasible;
  double scale = std::isnan(r.variance) ? 1.0 : std::max(1.0, r.variance / nominal_noise_);
  if (params_.floor_noise)
    scale *= gp::floorNoiseScale(r.rss_dbm, floor_,
                                 gp::FloorNoiseParams{params_.floor_band_db, params_.floor_noise_factor});
  pending_.push_back(Pending{world_.featuresOf(c), r.rss_dbm, scale, c});
  ++counters_.accepted;
  return ReadingStatus::kAccepted;
}

void JammerLocalizer::gateOutliers()
{
  const gp::GpRegressor& gp = surrogate_->model();
  if (params_.outlier_gate <= 0.0 || gp.size() == 0)
    return;
  const Eigen::Index b = static_cast<Eigen::Index>(pending_.size());
  Eigen::MatrixXd Xb(b, 3);
  for (Eigen::Index i = 0; i < b; ++i)
    Xb.row(i) = pending_[static_cast<std::size_t>(i)].features;
  Eigen::VectorXd mu, var;
  gp.predict(Xb, mu, var);  // the posterior before this batch, at the readings' own positions
  const double noise_db2 = gp.noiseVariance() * gp.scaling().scale * gp.scaling().scale;
  const double nu = params_.outlier_dof;
  for (Eigen::Index i = 0; i < b; ++i)
  {
    Pending& p = pending_[static_cast<std::size_t>(i)];
    const double z = (p.y - mu[i]) / std::sqrt(var[i] + noise_db2 * p.scale);
    if (!(std::abs(z) > params_.outlier_gate) || !(std::abs(p.y - mu[i]) > params_.outlier_gate_db))
      continue;
    // Capped: a reading 1000 sd off is as good as gone; an infinite scale would drop it from the model.
    p.scale *= std::min((nu + z * z) / (nu + 1.0), 1e6);
    p.gated = true;
    ++counters_.gated;
  }
}

bool JammerLocalizer::update()
{
  if (pending_.empty())
    return false;
  gateOutliers();
  const Eigen::Index b = static_cast<Eigen::Index>(pending_.size());
  Eigen::MatrixXd Xb(b, 3);
  Eigen::VectorXd yb(b), wb(b);
  const world::FeasibleSet& F = world_.feasibleSet();
  for (Eigen::Index i = 0; i < b; ++i)
  {
    const Pending& p = pending_[i];
    Xb.row(i) = p.features;
    yb[i] = p.y;
    wb[i] = p.scale;
    y_all_.push_back(p.y);
    cell_all_.push_back(p.cell);
    gated_all_.push_back(p.gated);
    const int k = F.indexOf(p.cell);
    if (k >= 0)
      ++visits_[k];
    if (!p.gated && (best_reading_ < 0 || p.y > y_all_[best_reading_]))
      best_reading_ = static_cast<int>(y_all_.size()) - 1;
  }
  pending_.clear();

  const gp::SurrogateUpdate u = surrogate_->update(Xb, yb, wb);
  times_.refit_ms = u.fit_ms;
  const auto t0 = Clock::now();
  computeEstimates();
  times_.posterior_ms = u.posterior_ms + msSince(t0);
  ++updates_;
  clearCommitments();  // the committed robots' readings are in the model now (or they never came)
  return true;
}

Estimate JammerLocalizer::cellEstimate(const world::Cell& c) const
{
  Estimate e;
  e.valid = true;
  e.cell = c;
  e.x = world_.geometry().centerX(c.i);
  e.y = world_.geometry().centerY(c.j);
  return e;
}

void JammerLocalizer::computeEstimates()
{
  const Eigen::VectorXd& mean = posteriorMean();
  const Eigen::VectorXd& variance = posteriorVariance();
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  Estimates e;
  if (best_reading_ >= 0)
    e.boe = cellEstimate(cell_all_[best_reading_]);
  const int sme = meanArgmax(mean);
  if (sme >= 0)
    e.sme = cellEstimate(F.cell(sme));
  if (const auto th = surrogate_->model().theta())
  {
    const double L = world_.featureLengthScale();
    e.theta.valid = true;
    e.theta.x = g.origin_x + L * (*th)[0];
    e.theta.y = g.origin_y + L * (*th)[1];
    e.theta.cell = g.cellAt(e.theta.x, e.theta.y);
  }
  if (variance.size() == mean.size() && sme >= 0)
  {
    CredibleRegion region = credibleRegion(F, g, mean, variance, params_.region_beta, e.sme.x, e.sme.y);
    e.region = std::move(region.cells);
    e.region_radius_m = region.radius_m;
    e.max_sigma_region_db = region.max_sigma_db;
  }
  e.jammers = peak_finder_.find(mean, variance, usableReadings(), params_.region_beta);
  if (e.sme.valid)
  {
    sme_history_.push_back(e.sme.cell);
    while (static_cast<int>(sme_history_.size()) > params_.stop_window)
      sme_history_.pop_front();
    bool stable = static_cast<int>(sme_history_.size()) == params_.stop_window;
    for (const world::Cell& c : sme_history_)
      stable = stable && std::hypot((c.i - e.sme.cell.i) * g.resolution, (c.j - e.sme.cell.j) * g.resolution) <=
                             params_.stop_radius_m;
    e.stop = stable && std::isfinite(e.region_radius_m) && e.region_radius_m <= params_.stop_region_m;
  }
  estimates_ = std::move(e);
}

std::vector<int> JammerLocalizer::unmeasuredAbove(const Estimate& peak, double level) const
{
  const Eigen::VectorXd& mean = posteriorMean();
  const Eigen::VectorXd& variance = planningVariance();
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  std::vector<int> out;
  if (!peak.valid || variance.size() != mean.size())
    return out;
  const int reach = static_cast<int>(std::ceil(params_.local_radius_m / g.resolution));
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di)
    {
      if (std::hypot(di * g.resolution, dj * g.resolution) > params_.local_radius_m)
        continue;
      const int k = F.indexOf(world::Cell{peak.cell.i + di, peak.cell.j + dj});
      if (!unreadCandidate(k))
        continue;
      if (mean[k] + params_.kappa * std::sqrt(std::max(variance[k], 0.0)) > level)
        out.push_back(k);
    }
  return out;
}

int JammerLocalizer::localTarget(const Estimate& peak, double level) const
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  if (!peak.valid || best_reading_ < 0)
    return -1;
  // Only when the peak is within one iteration's budget of the agent: interleaving a far local target with far
  // global ones makes the budget-cut paths oscillate between the two and measure neither.
  const world::Cell& a = F.cell(static_cast<std::size_t>(agent()));
  const double budget_m = params_.budget_steps * g.resolution;
  if (std::hypot(g.centerX(a.i) - peak.x, g.centerY(a.j) - peak.y) > budget_m)
    return -1;
  int best = -1;
  for (int k : unmeasuredAbove(peak, level))
    if (best < 0 || acquisition_map_[k] > acquisition_map_[best])
      best = k;
  return best;
}

std::vector<PeakReading> JammerLocalizer::usableReadings() const
{
  std::vector<PeakReading> usable;
  usable.reserve(y_all_.size());
  for (std::size_t r = 0; r < y_all_.size(); ++r)
    if (!gated_all_[r])
      usable.push_back(PeakReading{cell_all_[r], y_all_[r]});
  return usable;
}

bool JammerLocalizer::peakFinished(const JammerEstimate& e) const
{
  return e.boe.valid && e.sme.valid &&
         std::hypot(e.boe.x - e.sme.x, e.boe.y - e.sme.y) <= params_.exploit_radius_m &&
         unmeasuredAbove(e.sme, e.peak_dbm).empty();
}

bool JammerLocalizer::unreadCandidate(int k) const
{
  return k >= 0 && k != agent() && visits_[k] == 0 && !isCommittedTarget(k);
}

int JammerLocalizer::unreadNeighbour(const world::Cell& c) const
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const Eigen::VectorXd& mean = posteriorMean();
  int best = -1;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di)
    {
      const int k = F.indexOf(world::Cell{c.i + di, c.j + dj});
      if (unreadCandidate(k) && (best < 0 || mean[k] > mean[best]))
        best = k;
    }
  return best;
}

bool JammerLocalizer::searchFurther(AcquireResult& out)
{
  Robot& me = robots_[static_cast<std::size_t>(active_)];
  int& kept_target = me.search_target;
  const int previous_target = kept_target;
  const bool evidence_allowed =
      params_.search_evidence_patience == 0 || me.evidence_plans < params_.search_evidence_patience;
  const bool previous_evidence = me.search_target_evidence;
  kept_target = -1;  // set again below only when the unexplained UCB plans this step
  me.search_target_evidence = false;
  const std::vector<JammerEstimate>& jammers = estimates_.jammers;
  if (jammers.empty() || !peakFinished(jammers.front()))
    return false;  // no jammer yet, or the first is not measured out: the usual steps
  std::vector<const JammerEstimate*> finished;
  const JammerEstimate* unfinished = nullptr;
  for (const JammerEstimate& e : jammers)
  {
    if (peakFinished(e))
      finished.push_back(&e);
    else if (unfinished == nullptr)
      unfinished = &e;
  }
  // The field's peak is sharper than the model's: an unread neighbour of a finished estimate's best reading may
  // hold the jammer although its UCB is below that reading. Read those cells before leaving the peak.
  for (const JammerEstimate* e : finished)
  {
    const int n = unreadNeighbour(e->boe.cell);
    if (n >= 0)
    {
      out.target = world_.feasibleSet().cell(static_cast<std::size_t>(n));
      out.search = true;
      return true;
    }
  }
  if (unfinished != nullptr)
  {
    const int local = localTarget(unfinished->sme, unfinished->peak_dbm);
    if (local >= 0)
    {
      out.target = world_.feasibleSet().cell(static_cast<std::size_t>(local));
      out.search = true;
      return true;
    }
  }
  else if (static_cast<int>(jammers.size()) >= params_.max_jammers)
    return false;
  // Where could the list still gain a jammer? Where the UCB exceeds the floor test and the lobe test of every
  // finished estimate (PeakFinder would report nothing below them); elsewhere the field is explained.
  const Eigen::VectorXd& mean = posteriorMean();
  const Eigen::VectorXd& variance = planningVariance();
  const world::FeasibleSet& F = world_.feasibleSet();
  const world::GridGeometry& g = world_.geometry();
  Eigen::VectorXd explained(mean.size()), unexplained(mean.size());
  double best = -std::numeric_limits<double>::infinity();
  int evidence = -1;  // the best unread cell whose mean alone comes within search_evidence_db of the tests
  for (Eigen::Index k = 0; k < mean.size(); ++k)
  {
    const world::Cell& c = F.cell(static_cast<std::size_t>(k));
    explained[k] = peak_finder_.testLevel(finished, g.centerX(c.i), g.centerY(c.j));
    unexplained[k] = mean[k] + params_.kappa * std::sqrt(std::max(variance[k], 0.0)) - explained[k];
    if (!std::isfinite(unexplained[k]))
      unexplained[k] = -std::numeric_limits<double>::max();
    best = std::max(best, unexplained[k]);
    if (evidence_allowed && unexplained[k] > 0.0 && mean[k] >= explained[k] - params_.search_evidence_db &&
        unreadCandidate(static_cast<int>(k)) && (evidence < 0 || unexplained[k] > unexplained[evidence]))
      evidence = static_cast<int>(k);
  }
  // A jammer only its shoulder shows: the readings' excess over the found jammers' envelopes (SourceScan).
  SourceCandidate hidden;
  if (evidence_allowed && params_.search_scan_gain > 0.0)
  {
    hidden = source_scan_.best(usableReadings(), finished, explained, [this](int k) { return unreadCandidate(k); });
    if (hidden.gain_db2 < params_.search_scan_gain * nominal_noise_)
      hidden.cell = -1;
  }
  if (!(best > 0.0) && hidden.cell < 0)
    return false;  // nothing left that could hold a reportable jammer: refine what was found
  acquisition_map_ = std::move(unexplained);
  out.search = true;
  // The scan's cell first. Else keep heading for the last target while it is unread and may still hold a jammer:
  // the map's maximum moves as each path's readings arrive, and with a budget per iteration chasing every new
  // maximum reaches none. A bump the readings show comes first: the model smooths a jammer's sharp peak, so the
  // readings near a second one stay below the list's tests until one is taken at it, while far optimism is the
  // variance alone. Bumps that gave neither a new best reading nor an estimate for search_evidence_patience plans
  // give way to u's maximum.
  if (hidden.cell >= 0)
  {
    me.search_target_evidence = true;  // counts against the bump patience; recomputed every plan, not kept
    out.target = F.cell(static_cast<std::size_t>(hidden.cell));
  }
  else if (unreadCandidate(previous_target) && acquisition_map_[previous_target] > 0.0 &&
           (previous_evidence ? evidence_allowed : evidence < 0))
  {
    kept_target = previous_target;
    me.search_target_evidence = previous_evidence;
    out.target = F.cell(static_cast<std::size_t>(kept_target));
  }
  else if (evidence >= 0)
  {
    kept_target = evidence;
    me.search_target_evidence = true;
    out.target = F.cell(static_cast<std::size_t>(kept_target));
  }
  else
  {
    kept_target = meanArgmax(acquisition_map_);  // the strategy's own target on this map
    if (isCommittedTarget(kept_target))
      kept_target = -1;  // another robot's: acquire() makes it the least attractive cell
  }
  if (me.search_target_evidence)
    ++me.evidence_plans;
  return true;
}

AcquireResult JammerLocalizer::acquire(int robot)
{
  robotAt(robot);
  active_ = robot;
  Robot& me = robots_[static_cast<std::size_t>(robot)];
  const Eigen::VectorXd& mean = posteriorMean();
  const world::FeasibleSet& F = world_.feasibleSet();
  AcquireResult out;
  const auto t0 = Clock::now();
  // Patience of the local step: a new best reading (from any step) re-arms it; a local step without one counts.
  const double best_y = best_reading_ >= 0 ? y_all_[best_reading_] : -std::numeric_limits<double>::infinity();
  if (best_y > me.last_plan_best_y)
    me.local_failures = 0;
  else if (me.last_plan_local)
    ++me.local_failures;
  // The search's bump patience: a new best reading or a change of the list re-arms it (searchFurther counts).
  if (best_y > me.last_plan_best_y || estimates_.jammers.size() != me.last_plan_jammers)
    me.evidence_plans = 0;
  me.last_plan_best_y = best_y;
  me.last_plan_jammers = estimates_.jammers.size();
  if (strategy_->needsAcquisition())
  {
    if (mean.size() != static_cast<Eigen::Index>(F.size()))
      throw std::invalid_argument("JammerLocalizer::acquire: no reading ingested yet (" +
                                  std::to_string(counters_.accepted) +
                                  " accepted); call update() after an accepted addReading() first");
    if (!hallucinated_.empty() && team_variance_.size() == 0)
      team_variance_ = surrogate_->varianceAfter(hallucinated_);
    const Eigen::VectorXd& variance = planningVariance();
    acquisition_map_ = acquisition_->evaluate(surrogate_->model(), features_, mean, variance);
    // Keep the planner's input finite: a non-finite value becomes the least attractive one.
    double lowest = 0.0;
    bool any = false;
    for (Eigen::Index k = 0; k < acquisition_map_.size(); ++k)
      if (std::isfinite(acquisition_map_[k]))
      {
        lowest = any ? std::min(lowest, acquisition_map_[k]) : acquisition_map_[k];
        any = true;
      }
    for (Eigen::Index k = 0; k < acquisition_map_.size(); ++k)
      if (!std::isfinite(acquisition_map_[k]))
        acquisition_map_[k] = lowest;

    const Estimates& e = estimates_;
    // Exploit only when the small region is backed by data: the best reading lies inside the exploit disc.
    const bool backed = e.boe.valid && e.sme.valid &&
                        std::hypot(e.boe.x - e.sme.x, e.boe.y - e.sme.y) <= params_.exploit_radius_m;
    if (params_.search_jammers && searchFurther(out))
    {
      // The search set the map or the target; exploitation waits until it has nothing left to do.
    }
    else if (params_.exploit && backed && !e.region.empty() && std::isfinite(e.region_radius_m) &&
             e.region_radius_m <= params_.exploit_radius_m)
    {
      // Exploitation: the highest-mean unmeasured cell of the small credible region (else its best acquisition).
      int best = -1;
      for (int k : e.region)
        if (unreadCandidate(k) && (best < 0 || mean[k] > mean[best]))
          best = k;
      if (best < 0)
        for (int k : e.region)
          if (k != agent() && !isCommittedTarget(k) && (best < 0 || acquisition_map_[k] > acquisition_map_[best]))
            best = k;
      if (best >= 0)
      {
        out.target = F.cell(static_cast<std::size_t>(best));
        out.exploit = true;
      }
    }
    else if (params_.local_every > 0 && backed && updates_ % params_.local_every == 0 &&
             (params_.local_patience == 0 || me.local_failures < params_.local_patience))
    {
      const int local = localTarget(e.sme, best_y);
      if (local >= 0)
      {
        out.target = F.cell(static_cast<std::size_t>(local));
        out.local = true;
      }
    }
  }
  if (!committed_targets_.empty() && acquisition_map_.size() == static_cast<Eigen::Index>(F.size()))
  {
    // Never the target another robot committed to: the least attractive value there.
    const double lowest = acquisition_map_.minCoeff();
    for (int k : committed_targets_)
      acquisition_map_[k] = lowest;
  }
  me.last_plan_local = out.local;
  times_.acquisition_ms = msSince(t0);
  return out;
}

StepResult JammerLocalizer::plan(int robot)
{
  const world::FeasibleSet& F = world_.feasibleSet();
  const AcquireResult a = acquire(robot);
  planning::StrategyRequest request;
  request.target = a.target;
  const auto t0 = Clock::now();
  static const Eigen::VectorXd kEmpty;
  const planning::StrategyResult r =
      strategy_->next(F, agent(), strategy_->needsAcquisition() ? acquisition_map_ : kEmpty, strategy_rng_, request);
  times_.plan_ms = msSince(t0);
  robots_[static_cast<std::size_t>(robot)].agent = r.agent;
  StepResult out;
  out.status = r.status;
  out.message = r.message;
  out.target = r.target >= 0 ? F.cell(static_cast<std::size_t>(r.target)) : r.agent_cell;
  out.path = r.path_cells;
  out.waypoints = r.waypoint_cells;
  out.length_m = r.length_m;
  out.exploit = a.exploit;
  out.local = a.local;
  out.search = a.search;
  return out;
}

StepResult JammerLocalizer::step()
{
  update();
  return plan();
}

}  // namespace localization
}  // namespace active_jammer_localization
