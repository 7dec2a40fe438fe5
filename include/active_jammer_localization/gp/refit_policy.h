// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_POLICY_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_POLICY_H

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief When the hyperparameters of a growing GP are re-optimised, and with how much effort. Defaults in brackets
 *        are the paper's (scikit-learn refitting a fresh GaussianProcessRegressor on every batch).
 */
struct RefitParams
{
  int refit_every = 1;       //!< re-optimise at least every k-th update, incremental updates between [1]
  /** @brief Also re-optimise as soon as the data grew by this fraction since the last refit (0 = off): the
   *         hyperparameters move most while n is small, so refits concentrate early. [0] */
  double refit_growth = 0.0;
  /** @brief true: every refit starts from the initial hyperparameters with `restarts` random restarts; false:
   *         refits after the first warm-start from the last optimum with `warm_restarts`. [true] */
  bool refit_cold = true;
  int restarts = 3;                   //!< random restarts of a cold fit (always the first one) [3]
  int warm_restarts = 1;              //!< random restarts of a warm refit [1]
  int max_fit_iterations = 100;       //!< L-BFGS-B iterations per start of a cold fit [100]
  int warm_max_fit_iterations = 100;  //!< L-BFGS-B iterations per start of a warm refit [100]
  /** @brief Once readings are merged per cell (BoundedGpSurrogate above ModelBounds::exact_max_readings), a refit
   *         maximises the exact LML of at most this many cells' merged readings (all of them while they fit; else
   *         half at the highest readings, half by coverage), so one LML evaluation costs at most O(lml_max_cells^3).
   *         The exact regime refits on all readings, as before. [100] */
  int lml_max_cells = 100;
};

/** @brief What one update of the surrogate does: an incremental update, or a refit (cold or warm) and its effort. */
struct RefitDecision
{
  bool refit = false;      //!< re-optimise the hyperparameters (else: condition on the new readings, O(n^2 b))
  bool cold = false;       //!< start from the initial hyperparameters (else from the last optimum)
  int restarts = 0;        //!< random restarts on top of the start point
  int max_iterations = 0;  //!< L-BFGS-B iterations per start
};

/**
 * @brief The refit policy of the GP surrogate: decides per update whether to refit, cold or warm, with how many
 *        restarts and iterations, and counts the refits and the failed ones.
 *
 * The first update always refits cold. Afterwards an update refits when refit_every updates have passed since the
 * last refit, or (refit_growth > 0) when n >= (1 + refit_growth) x the n of the last refit.
 */
class RefitPolicy
{
public:
  /** @throw std::invalid_argument naming the offending RefitParams field */
  explicit RefitPolicy(const RefitParams& params = RefitParams());

  /** @brief Check ranges. @throw std::invalid_argument naming the offending field */
  static void validate(const RefitParams& params);

  /**
   * @brief Decide for the next update and count it (and the refit, if one is decided).
   * @param[in] n readings in the model after this update
   */
  RefitDecision next(long n);
  /** @brief Measure growth in another unit from now on (BoundedGpSurrogate: readings, then merged cells): the last
   *         refit's n becomes n. */
  void rebase(long n) { last_refit_n_ = n; }
  /** @brief Count a refit that failed (every start failed or the fit threw; the previous hyperparameters stay). */
  void countFailure() { ++failures_; }

  const RefitParams& params() const { return params_; }
  int updates() const { return updates_; }    //!< next() calls
  int refits() const { return refits_; }      //!< refits decided (the first, cold one included)
  int failures() const { return failures_; }  //!< countFailure() calls

private:
  RefitParams params_;
  int updates_ = 0;
  int refits_ = 0;
  int failures_ = 0;
  int last_refit_update_ = 0;
  long last_refit_n_ = 0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_REFIT_POLICY_H
