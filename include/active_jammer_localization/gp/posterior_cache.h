// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H

#include <cstdint>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Posterior mean and variance over a fixed query set (all of F) kept up to date as the GP grows.
 *
 * Stores W = K(Q, X) L^-T (|Q| x n doubles: 30k x 200 = 48 MB, with spare columns). After
 * GpRegressor::addPoints() (same factorVersion(), more rows) only the new columns of W and the mean/variance
 * increments are computed, O(|Q| n b) for b new readings, instead of
 * the O(|Q| n^2) full predict; after any full factorisation (refit, new hyperparameters) everything is
 * recomputed. The results equal GpRegressor::predict() to rounding.
 */
class PosteriorCache
{
public:
  /** @param[in] query the query rows (|Q| x d), e.g. WorldModel::gpFeatures() */
  explicit PosteriorCache(Eigen::MatrixXd query);

  /** @brief Bring mean() and variance() up to date with gp; returns true if the update was incremental. */
  bool update(const GpRegressor& gp);

  const Eigen::VectorXd& mean() const { return mean_; }          //!< [dBm], query order
  const Eigen::VectorXd& variance() const { return variance_; }  //!< latent variance [dB^2], query order
  const Eigen::MatrixXd& query() const { return query_; }
  long fullUpdates() const { return full_updates_; }
  long incrementalUpdates() const { return incremental_updates_; }

private:
  void full(const GpRegressor& gp);
  void extend(const GpRegressor& gp, Eigen::Index n_old);
  void finish(const GpRegressor& gp);

  Eigen::MatrixXd query_;
  Eigen::MatrixXd W_;          //!< |Q| x capacity; the first rows_ columns are K(Q, X) L^-T
  Eigen::VectorXd prior_var_;  //!< k(q, q), standardised units
  Eigen::VectorXd prior_mean_; //!< m(q), standardised units
  Eigen::VectorXd explained_;  //!< row squared norms of W
  Eigen::VectorXd mu_;         //!< standardised posterior mean minus prior mean: W v
  Eigen::VectorXd mean_, variance_;
  std::uint64_t version_ = 0;
  Eigen::Index rows_ = -1;
  long full_updates_ = 0;
  long incremental_updates_ = 0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_POSTERIOR_CACHE_H
