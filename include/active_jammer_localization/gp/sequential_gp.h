// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_SEQUENTIAL_GP_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_SEQUENTIAL_GP_H

#include <random>

#include "active_jammer_localization/gp/gp_regressor.h"
#include "active_jammer_localization/gp/hyperparameter_fitter.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief The default update policy of the BO loop: a cold fit on the initial data (warm start +
 *        FitParams::restarts random starts), then per batch of new readings either an incremental O(n^2)
 *        update (hyperparameters and scaling fixed) or, every FitParams::refit_every-th batch, a full
 *        re-fit (scaling recomputed) warm-started from the previous optimum + FitParams::warm_restarts.
 */
class SequentialGp
{
public:
  SequentialGp(GpRegressor prototype, const FitParams& params);

  /** @brief Cold fit on the initial readings (replaces any data). */
  FitResult initialize(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                       const Eigen::VectorXd& noise_scale = Eigen::VectorXd());
  /**
   * @brief Add a batch. Every refit_every-th batch re-optimises a copy on all data (new scaling, warm start +
   *        warm_restarts) and adopts it if it gains >= min_lml_gain nats over the incrementally updated model.
   * @return the refit's result (optimized = true) when this batch triggered one, else optimized = false
   */
  FitResult add(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                const Eigen::VectorXd& noise_scale = Eigen::VectorXd());

  const GpRegressor& model() const { return gp_; }
  GpRegressor& mutableModel() { return gp_; }
  int updates() const { return updates_; }
  int refits() const { return refits_; }                //!< optimisations run (initial one included)
  int adoptedRefits() const { return adopted_refits_; }  //!< refits whose model replaced the incremental one
  /** @brief LML of all readings in dBm units: logMarginalLikelihood() - n log(scale). */
  static double rawLml(const GpRegressor& gp);

private:
  GpRegressor gp_;
  FitParams params_;
  HyperparameterFitter fitter_;
  std::mt19937 rng_;
  int updates_ = 0;
  int refits_ = 0;
  int adopted_refits_ = 0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_SEQUENTIAL_GP_H
