// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_POSTERIOR_CACHE_H
#define ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_POSTERIOR_CACHE_H

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace localization
{
/**
 * @brief GP posterior over every cell of F, kept up to date by rank-b updates between hyperparameter refits.
 *
 * rebuild() conditions on the regressor's data, hyperparameters and scaling (O(n^3 + |F| n^2) with variance,
 * O(n^3 + |F| n) mean-only). append() adds b readings with everything fixed: the Cholesky factor grows by b rows and
 * the mean and variance over F change by an O(|F| n b) update (mean-only: O(|F| n)), instead of a full prediction.
 * The numbers equal GpRegressor::predict() on the same data (the noise term is s_n^2 w_i + alpha, as there).
 *
 * With variance: V = L^-1 K(X, F) (n x |F|), mean = m(F) + V^T L^-1 r, var = k(F, F) - colsum(V .* V).
 * Mean-only: K(X, F) is cached and mean = m(F) + K(F, X) (K + D)^-1 r.
 */
class PosteriorCache
{
public:
  /**
   * @param[in] query |F| x d feature rows (WorldModel::gpFeatures())
   * @param[in] with_variance also maintain the variance (needed by the acquisition)
   * @param[in] capacity readings expected (storage is reserved once; more is allowed, it grows)
   */
  PosteriorCache(Eigen::MatrixXd query, bool with_variance, int capacity);

  /** @brief Condition on gp's data and hyperparameters from scratch. */
  void rebuild(const gp::GpRegressor& gp);
  /**
   * @brief Add readings with the hyperparameters and scaling of the last rebuild() (gp must be the same model).
   * @param[in] X b x d feature rows, y b readings [dBm], w b noise scales (empty = 1)
   */
  void append(const gp::GpRegressor& gp, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
              const Eigen::VectorXd& w = Eigen::VectorXd());

  /** @brief Posterior mean of the latent field over F [dBm]. */
  Eigen::VectorXd mean() const;
  /** @brief Posterior variance over F [dB^2] (>= 0); empty when built without variance. */
  Eigen::VectorXd variance() const;
  bool withVariance() const { return with_variance_; }
  Eigen::Index size() const { return n_; }
  /** @brief Absolute jitter added to the last factorisation (standardised units), 0 when none was needed. */
  double jitter() const { return jitter_; }

private:
  void factorFromScratch();
  void ensureCapacity(Eigen::Index n);
  Eigen::VectorXd solveAlpha() const;

  Eigen::MatrixXd query_;
  bool with_variance_;
  Eigen::Index capacity_;
  Eigen::Index n_ = 0;

  gp::TargetScaling scaling_;
  Eigen::MatrixXd X_;       // capacity x d
  Eigen::VectorXd r_;       // standardised residuals y_std - m(x)
  Eigen::VectorXd noise_;   // noise diagonal per reading
  Eigen::MatrixXd L_;       // capacity x capacity, lower factor in the top-left n x n
  Eigen::VectorXd a_;       // L^-1 r
  // capacity x |F|: L^-1 K(X, F) (variance) or K(X, F) (mean-only). Single precision: it is the O(|F| n^2) part,
  // and float halves its time and memory; the variance error stays ~1e-6 of the prior variance.
  Eigen::MatrixXf V_;
  Eigen::MatrixXf Lf_;      // float copy of L for the big triangular solve
  Eigen::VectorXd prior_mean_;  // m(F), standardised
  Eigen::VectorXd prior_var_;   // k(F, F), standardised
  Eigen::VectorXd mean_std_;    // posterior mean, standardised (variance mode)
  Eigen::VectorXd var_std_;     // posterior variance, standardised
  double jitter_ = 0.0;
};

}  // namespace localization
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_LOCALIZATION_POSTERIOR_CACHE_H
