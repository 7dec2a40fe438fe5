// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/localization/localizer_params.h"

#include <cmath>
#include <stdexcept>

namespace active_jammer_localization
{
namespace localization
{
MeanKind meanKindFromString(const std::string& name)
{
  if (name == "zero")
    return MeanKind::Zero;
  if (name == "constant")
    return MeanKind::Constant;
  if (name == "log_distance")
    return MeanKind::LogDistance;
  throw std::invalid_argument("unknown mean '" + name + "' (known: zero, constant, log_distance)");
}

const char* meanKindName(MeanKind kind)
{
  switch (kind)
  {
    case MeanKind::Zero:
      return "zero";
    case MeanKind::Constant:
      return "constant";
    case MeanKind::LogDistance:
      return "log_distance";
  }
  return "unknown";
}

LocalizerParams paperProfile()
{
  return LocalizerParams();  // the struct's defaults are the paper's
}

LocalizerParams bestProfile()
{
  LocalizerParams p;
  // Compared on the development scenarios of scripts/make_devmaps.sh, which share no area with the bundled report
  // scenarios; docs/RESULTS.md ("Scenario roles and the selection protocol") says which value was chosen where.
  p.mean = MeanKind::Zero;
  p.floor_noise = true;
  p.refit_every = 10;
  p.refit_growth = 0.2;
  p.refit_cold = false;
  p.warm_restarts = 1;
  p.warm_max_fit_iterations = 50;
  p.exploit = true;
  p.local_every = 1;
  p.search_jammers = true;
  return p;
}

LocalizerParams profileByName(const std::string& name)
{
  if (name == "paper")
    return paperProfile();
  if (name == "best")
    return bestProfile();
  throw std::invalid_argument("unknown profile '" + name + "' (known: best, paper)");
}

namespace
{
void require(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("invalid localizer parameter: " + what);
}
}  // namespace

void validate(const LocalizerParams& p)
{
  require(p.initial_readings >= 0, "initial_readings must be >= 0");
  require(p.readings_per_iteration >= 1, "readings_per_iteration (b_n) must be >= 1");
  require(p.iterations >= 0, "iterations must be >= 0");
  require(!p.noise_variance_db2 || (std::isfinite(*p.noise_variance_db2) && *p.noise_variance_db2 > 0.0),
          "noise_variance_db2 must be finite and > 0 (absent = the scenario's measurement.noise_variance)");
  require(std::isfinite(p.kappa) && p.kappa >= 0.0, "kappa must be finite and >= 0");
  require(!std::isnan(p.budget_steps) && p.budget_steps >= 1.0, "budget_steps (delta) must be >= 1 (or inf)");
  require(std::isfinite(p.lambda_len) && std::isfinite(p.lambda_info) && p.lambda_info >= 0.0 &&
              p.lambda_len > p.lambda_info,
          "need lambda_len > lambda_info >= 0");
  require(p.connectivity == 4 || p.connectivity == 8, "connectivity must be 4 or 8");
  require(p.floor_band_db >= 0.0 && p.floor_noise_factor >= 1.0, "floor_band_db >= 0, floor_noise_factor >= 1");
  try
  {
    gp::RefitPolicy::validate(p);
  }
  catch (const std::invalid_argument& e)
  {
    require(false, e.what());
  }
  require(p.exact_max_readings >= 0 && p.inducing_max >= 1, "exact_max_readings must be >= 0, inducing_max >= 1");
  require(std::isfinite(p.outlier_gate) && p.outlier_gate >= 0.0 && std::isfinite(p.outlier_gate_db) &&
              p.outlier_gate_db >= 0.0 && std::isfinite(p.outlier_dof) && p.outlier_dof > 0.0,
          "outlier_gate and outlier_gate_db must be finite and >= 0 (outlier_gate 0 = off), outlier_dof finite, > 0");
  require(p.exploit_radius_m >= 0.0 && p.region_beta >= 0.0, "exploit_radius_m, region_beta must be >= 0");
  require(p.team_hallucinations >= 1, "team_hallucinations >= 1");
  require(p.local_every >= 0 && std::isfinite(p.local_radius_m) && p.local_radius_m >= 0.0 && p.local_patience >= 0,
          "local_every >= 0, local_radius_m finite and >= 0, local_patience >= 0");
  require(std::isfinite(p.search_evidence_db), "search_evidence_db must be finite");
  require(p.search_evidence_patience >= 0, "search_evidence_patience must be >= 0");
  require(std::isfinite(p.search_scan_gain) && p.search_scan_gain >= 0.0, "search_scan_gain must be finite and >= 0");
  PeakFinder::validate(p);
  require(p.stop_window >= 1 && p.stop_radius_m >= 0.0 && p.stop_region_m >= 0.0, "stop rule values");
}

}  // namespace localization
}  // namespace active_jammer_localization
