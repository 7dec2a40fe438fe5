// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_SURROGATE_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_SURROGATE_H

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"
#include "active_jammer_localization/gp/model_bounds.h"
#include "active_jammer_localization/gp/refit_policy.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief Settings every surrogate takes. */
struct SurrogateParams
{
  RefitParams refit;          //!< when to re-optimise the hyperparameters, and with how much effort
  FitParams fit;              //!< optimiser settings (max_iterations is set per refit by the policy)
  ModelBounds bounds;         //!< size bounds (BoundedGpSurrogate only)
  bool with_variance = true;  //!< maintain the posterior variance over the query set (the acquisition needs it)
  int capacity = 256;         //!< readings expected (storage reserved once; more is allowed)
};

/** @brief Which model is behind a surrogate's posterior. */
enum class Regime
{
  kExact,   //!< a GP on every reading
  kMerged,  //!< readings merged per cell; at most ModelBounds::inducing_max cells per rebuild
};

/** @brief Sizes and counters of a surrogate (what a user checks to see the cost stays bounded). */
struct SurrogateStats
{
  Regime regime = Regime::kExact;
  long readings = 0;  //!< readings in the model
  long rejected = 0;  //!< readings update() dropped: non-finite value or feature, non-positive noise scale
  long cells = 0;     //!< distinct inputs (visited cells) seen
  long rows = 0;      //!< rows of the GP behind the posterior (merged: centre rows + rows appended since)
  long centres = 0;   //!< merged regime: cells that were rows at the last rebuild (the inducing cells) [0 in exact]
  long lml_rows = 0;  //!< rows of the last refit's LML
  long rebuilds = 0;  //!< posterior rebuilds (refits, compactions, the switch)
};

/** @brief What one Surrogate::update() did. */
struct SurrogateUpdate
{
  RefitDecision decision;    //!< the refit policy's decision for this update
  bool fit_failed = false;   //!< the refit failed (counted in RefitPolicy::failures(); old hyperparameters kept)
  double fit_ms = 0.0;       //!< wall time of the refit, or of the regressor's incremental update [ms]
  double posterior_ms = 0.0; //!< wall time of the posterior over the query set [ms]
};

/**
 * @brief The GP surrogate of the field with its posterior over a fixed query set (the cells of F): what the BO loop
 *        talks to. update() takes a batch of readings and brings mean() and variance() over the query rows up to
 *        date, refitting the hyperparameters when the RefitPolicy says so.
 *
 * ExactGpSurrogate is the exact GP on every reading; BoundedGpSurrogate (what the localizer uses) is the exact GP up
 * to a number of readings, then readings merged per cell with at most ModelBounds::inducing_max rows.
 */
class Surrogate
{
public:
  virtual ~Surrogate() = default;

  /**
   * @brief Add b readings and update the posterior over the query set.
   * @param[in] X b x d feature rows; y b readings [dBm]; noise_scale b noise scales w_i >= 1 (empty = all 1)
   * @throw std::invalid_argument on inconsistent sizes or the wrong feature dimension
   */
  virtual SurrogateUpdate update(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                 const Eigen::VectorXd& noise_scale) = 0;

  /** @brief Posterior mean of the latent field over the query rows [dBm] (empty before the first update()). */
  virtual const Eigen::VectorXd& mean() const = 0;
  /** @brief Posterior variance over the query rows [dB^2]; empty without SurrogateParams::with_variance. */
  virtual const Eigen::VectorXd& variance() const = 0;
  /** @brief Posterior variance over the query rows after hallucinated readings at the query rows `at` (their values
   *         the posterior mean; PosteriorCache::varianceAfter()): what a team's next robot plans on, knowing where
   *         the others will read. @throw std::logic_error without SurrogateParams::with_variance */
  virtual Eigen::VectorXd varianceAfter(const std::vector<int>& at) const = 0;
  /** @brief The regressor with the current hyperparameters (kernel, mean function, readings, posterior samples). */
  virtual const GpRegressor& model() const = 0;
  /** @brief Readings in the model. */
  virtual Eigen::Index size() const = 0;
  /** @brief The refit policy and its counters (updates, refits, failures). */
  virtual const RefitPolicy& refitPolicy() const = 0;
  /** @brief Sizes and counters. */
  virtual SurrogateStats stats() const = 0;
};

using SurrogatePtr = std::unique_ptr<Surrogate>;

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_SURROGATE_H
