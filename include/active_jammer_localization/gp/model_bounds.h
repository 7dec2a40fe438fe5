// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_MODEL_BOUNDS_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_MODEL_BOUNDS_H

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Size bounds of BoundedGpSurrogate: its cost grows with what was learned (visited cells), not with how many
 *        readings the receiver streamed. Defaults in brackets (docs/GP.md: how they were chosen).
 */
struct ModelBounds
{
  /** @brief The exact GP on every reading (ExactGpSurrogate) up to this many readings; beyond, readings are merged
   *         per cell (exact) and the model is bounded by inducing_max. The paper's sampling (35 + 2 x 80 readings)
   *         stays below it. [200] */
  int exact_max_readings = 200;
  /** @brief Merged regime: the rows of the GP after a rebuild, at most this many cells: every visited cell while
   *         they fit (the exact GP on the readings), else as many centre cells (half at the highest readings, half
   *         by coverage) that absorb the readings of the others with a displacement variance. [100] */
  int inducing_max = 100;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_MODEL_BOUNDS_H
