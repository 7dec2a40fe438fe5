// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_BOUNDED_GP_SURROGATE_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_BOUNDED_GP_SURROGATE_H

#include <memory>
#include <random>
#include <vector>

#include "active_jammer_localization/gp/exact_gp_surrogate.h"
#include "active_jammer_localization/gp/merged_readings.h"
#include "active_jammer_localization/gp/posterior_cache.h"
#include "active_jammer_localization/gp/surrogate.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief The surrogate whose cost is bounded by what was learned (visited cells), not by how many readings came in:
 *        what the localizer uses.
 *
 * Exact regime: an ExactGpSurrogate on every reading while there are at most ModelBounds::exact_max_readings
 * (identical to it, update for update). Beyond, the merged regime: readings that share an input (a grid cell) are
 * merged into their sufficient statistics (MergedReadings), and the posterior comes from a GP on one row per cell,
 * which is exact for Gaussian noise (the replicate terms keep the LML and the noise estimate exact too), as long as
 * the visited cells fit in ModelBounds::inducing_max. When they do not, a rebuild keeps inducing_max centre cells
 * (half at the highest merged readings, half by coverage: farthest point in the kernel's metric) and every other
 * cell's readings enter the row of its most correlated centre with the extra noise of the displacement,
 * k(c, c) + k(z, z) - 2 k(c, z) (an independent-conditional approximation, like FITC with one inducing point per
 * reading). Between rebuilds each batch appends one exact row per cell it visited (the rank-b update of the
 * PosteriorCache); a rebuild compacts the rows when they reach twice the rows of a rebuild, and at every refit.
 * Refits maximise the exact LML of at most RefitParams::lml_max_cells cells' merged readings (the same selection)
 * and are triggered by growth in those LML cells, not readings (beyond lml_max_cells by refit_every alone). So an
 * update costs O(|Q| m b) for m rows and b visited cells, a rebuild O(m^3 + |Q| m^2) and one LML evaluation
 * O(lml_max_cells^3), whatever the number of readings.
 */
class BoundedGpSurrogate : public Surrogate
{
public:
  /**
   * @param[in] prototype the unfitted regressor (kernel, mean, initial hyperparameters) a cold refit starts from
   * @param[in] query |Q| x d query rows (WorldModel::gpFeatures())
   * @param[in] params refit policy, optimiser, size bounds, variance, capacity of the exact regime
   * @throw std::invalid_argument on invalid refit settings or bounds (exact_max_readings >= 0, inducing_max >= 1)
   */
  BoundedGpSurrogate(GpRegressor prototype, Eigen::MatrixXd query, const SurrogateParams& params);

  /** @brief As Surrogate::update(); rows with a non-finite value or feature, or a noise scale <= 0, are dropped and
   *         counted (stats().rejected). */
  SurrogateUpdate update(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                         const Eigen::VectorXd& noise_scale) override;

  const Eigen::VectorXd& mean() const override;
  const Eigen::VectorXd& variance() const override;
  /** @brief The regressor behind the posterior (merged regime: on the centre rows and the rows appended since). */
  Eigen::VectorXd varianceAfter(const std::vector<int>& at) const override;
  const GpRegressor& model() const override;
  Eigen::Index size() const override { return static_cast<Eigen::Index>(table_.readings()); }
  const RefitPolicy& refitPolicy() const override;
  SurrogateStats stats() const override;

  /** @brief Every reading's sufficient statistics per cell (kept in both regimes). */
  const MergedReadings& readings() const { return table_; }
  /** @brief Cells (MergedReadings indices) that were rows at the last rebuild of the merged regime. */
  const std::vector<Eigen::Index>& centres() const { return centres_; }
  Regime regime() const { return exact_ ? Regime::kExact : Regime::kMerged; }

private:
  /** @brief Leave the exact regime: gp_ and the policy continue from the exact model's (the next rebuild, with
   *         its hyperparameters and scaling, is continuous while the cells fit in inducing_max). */
  void switchToMerged();
  /** @brief Re-choose the rows (all cells, or centres) with gp_'s hyperparameters and the given scaling; condition
   *         gp_ on them and rebuild the posterior. */
  void rebuild(const TargetScaling& scaling);
  /** @brief The cells a refit's LML sees, min(cells, RefitParams::lml_max_cells): what the refit policy's growth
   *         counts (more cells than the LML takes do not change the fit's input size, only refit_every applies). */
  long lmlCells() const;
  /** @brief Refit on the LML cells; gp_ gets the new hyperparameters (conditioned by the next rebuild()). */
  bool refit(const RefitDecision& d);
  /**
   * @brief m cells: the ceil(m/2) highest merged readings, then farthest point (lowest covariance to the chosen
   *        ones) under gp_'s kernel. Deterministic (ties: the lower index).
   * @param[out] centre_of (optional) per cell the chosen cell of highest covariance; cov_to_centre that covariance
   */
  std::vector<Eigen::Index> selectCells(Eigen::Index m, std::vector<Eigen::Index>* centre_of,
                                        Eigen::VectorXd* cov_to_centre) const;

  const GpRegressor prototype_;
  Eigen::MatrixXd query_;
  SurrogateParams params_;
  MergedReadings table_;
  std::unique_ptr<ExactGpSurrogate> exact_;  // the exact regime; null after the switch

  // Merged regime.
  GpRegressor gp_;
  RefitPolicy policy_;
  std::mt19937 rng_;
  std::unique_ptr<PosteriorCache> cache_;
  std::vector<Eigen::Index> centres_;
  long rejected_ = 0;
  long lml_rows_ = 0;
  long rebuilds_ = 0;        // of the merged regime
  long exact_rebuilds_ = 0;  // of the exact regime, at the switch
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_BOUNDED_GP_SURROGATE_H
