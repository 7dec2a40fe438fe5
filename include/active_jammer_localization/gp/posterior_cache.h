// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H

#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Exact GP posterior over a fixed query set (every cell of F), kept up to date by rank-b updates between
 *        hyperparameter refits.
 *
 * rebuild() conditions on the regressor's data, hyperparameters and scaling (O(n^3 + |Q| n^2) with variance,
 * O(n^3 + |Q| n) mean-only). append() takes the readings the regressor gained since (GpRegressor::addPoints(),
 * everything else fixed): the cache's Cholesky factor grows by b rows and the mean and variance over Q change by an
 * O(|Q| n b) update (mean-only: O(|Q| n)), instead of a full prediction. The numbers equal GpRegressor::predict() on
 * the same data (the noise term is s_n^2 w_i + alpha, as there) to single precision.
 *
 * With variance: V = L^-1 K(X, Q) (n x |Q|), mean = m(Q) + V^T L^-1 r, var = k(Q, Q) - colsum(V .* V).
 * Mean-only: K(X, Q) is cached and mean = m(Q) + K(Q, X) (K + D)^-1 r.
 */
class PosteriorCache
{
public:
  /**
   * @param[in] query |Q| x d feature rows (WorldModel::gpFeatures())
   * @param[in] with_variance also maintain the variance (needed by the acquisition)
   * @param[in] capacity readings expected (storage is reserved once; more is allowed, it grows)
   */
  PosteriorCache(Eigen::MatrixXd query, bool with_variance, int capacity);

  /**
   * @brief Condition on gp's data, hyperparameters and scaling from scratch.
   * @throw std::invalid_argument when the query rows do not have the kernel's dimension
   */
  void rebuild(const GpRegressor& gp);
  /**
   * @brief Condition on the rows gp gained since the last rebuild()/append() (gp.size() - size() of them).
   * @throw std::logic_error when gp's hyperparameters or scaling changed since rebuild(), or it lost rows
   */
  void append(const GpRegressor& gp);

  /** @brief Posterior mean of the latent field over Q [dBm], query order. */
  const Eigen::VectorXd& mean() const { return mean_; }
  /** @brief Posterior variance over Q [dB^2] (>= 0), query order; empty when built without variance. */
  const Eigen::VectorXd& variance() const { return variance_; }
  /**
   * @brief Posterior variance over Q after readings at the query rows `at` whose values would be the posterior mean
   *        (GP-BUCB's hallucinated readings: the mean does not change, the variance shrinks as a real reading there
   *        would shrink it): var - diag(C (C_aa + s_n^2 I)^-1 C^T), C = posterior covariance of Q with the rows at.
   *        O(|Q| n m) for m = at.size(). A query row may repeat (two hallucinated readings there).
   * @param[in] gp the regressor of the last rebuild()/append() (kernel, noise)
   * @param[in] at query row indices
   * @throw std::logic_error without variance or when gp was refitted since; std::out_of_range for a bad index
   */
  Eigen::VectorXd varianceAfter(const GpRegressor& gp, const std::vector<int>& at) const;
  /** @brief Readings conditioned on. */
  Eigen::Index size() const { return n_; }
  long rebuilds() const { return rebuilds_; }  //!< rebuild() calls
  long appends() const { return appends_; }    //!< append() calls that added readings

private:
  void ensureCapacity(Eigen::Index n);
  /** @brief mean_ and variance_ in dBm units from the standardised state. */
  void finish();

  Eigen::MatrixXd query_;
  bool with_variance_;
  Eigen::Index capacity_;
  Eigen::Index n_ = 0;

  TargetScaling scaling_;
  Eigen::VectorXd hyperparameters_;  // of the last rebuild(): append() requires them unchanged
  Eigen::MatrixXd L_;       // capacity x capacity, lower factor in the top-left n x n
  Eigen::VectorXd a_;       // L^-1 r, r = standardised residuals y_std - m(x)
  // capacity x |Q|: L^-1 K(X, Q) (variance) or K(X, Q) (mean-only). Single precision: it is the O(|Q| n^2) part,
  // and float halves its time and memory; the variance error stays ~1e-6 of the prior variance.
  Eigen::MatrixXf V_;
  Eigen::VectorXd prior_mean_;  // m(Q), standardised
  Eigen::VectorXd prior_var_;   // k(Q, Q), standardised
  Eigen::VectorXd mean_std_;    // posterior mean, standardised (variance mode)
  Eigen::VectorXd var_std_;     // posterior variance, standardised
  Eigen::VectorXd mean_, variance_;
  long rebuilds_ = 0;
  long appends_ = 0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H
