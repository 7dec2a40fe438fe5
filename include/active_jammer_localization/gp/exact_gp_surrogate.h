// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_EXACT_GP_SURROGATE_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_EXACT_GP_SURROGATE_H

#include <random>

#include "active_jammer_localization/gp/posterior_cache.h"
#include "active_jammer_localization/gp/surrogate.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief The exact GP surrogate: a GpRegressor on every reading, refitted by the RefitPolicy, with its posterior
 *        over the query set in a PosteriorCache.
 *
 * A refit conditions the regressor on all readings (new scaling), optimises the hyperparameters (cold: from a copy
 * of the prototype, i.e. the initial hyperparameters; warm: from the last optimum) and rebuilds the cache. Between
 * refits the regressor and the cache take the new readings incrementally (hyperparameters and scaling fixed). A
 * refit that fails (every start failed, or the fit threw) keeps the previous hyperparameters on the new data and
 * is counted.
 */
class ExactGpSurrogate : public Surrogate
{
public:
  /**
   * @param[in] prototype the unfitted regressor (kernel, mean function, initial hyperparameters) a cold refit
   *            starts from
   * @param[in] query |Q| x d query rows (WorldModel::gpFeatures())
   * @param[in] params refit policy, optimiser (FitParams::seed seeds the restarts), variance, capacity
   * @throw std::invalid_argument on invalid refit settings
   */
  ExactGpSurrogate(GpRegressor prototype, Eigen::MatrixXd query, const SurrogateParams& params);

  SurrogateUpdate update(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                         const Eigen::VectorXd& noise_scale) override;

  const Eigen::VectorXd& mean() const override { return cache_.mean(); }
  const Eigen::VectorXd& variance() const override { return cache_.variance(); }
  Eigen::VectorXd varianceAfter(const std::vector<int>& at) const override { return cache_.varianceAfter(gp_, at); }
  const GpRegressor& model() const override { return gp_; }
  Eigen::Index size() const override { return gp_.size(); }
  const RefitPolicy& refitPolicy() const override { return policy_; }
  /** @brief Regime kExact; cells are not tracked (0). */
  SurrogateStats stats() const override;
  /** @brief The posterior over the query set (rebuild and append counts). */
  const PosteriorCache& posterior() const { return cache_; }

private:
  /** @brief Refit on all readings (the regressor's plus the batch); returns false when the fit failed. */
  bool refit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w, const RefitDecision& d);

  const GpRegressor prototype_;
  GpRegressor gp_;
  SurrogateParams params_;
  RefitPolicy policy_;
  std::mt19937 rng_;
  PosteriorCache cache_;
  long rejected_ = 0;
  long lml_rows_ = 0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_EXACT_GP_SURROGATE_H
