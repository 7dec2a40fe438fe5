// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_ELAPSED_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_ELAPSED_H

#include <chrono>

namespace active_jammer_localization
{
/** @brief The clock of every stage time the package reports (monotonic: wall-clock jumps do not enter timings). */
using StageClock = std::chrono::steady_clock;

/** @brief Milliseconds since t0 on StageClock. Header-only and in the lowest module (gp) so that every module and
 *         tool that reports stage times uses the same one. */
inline double msSince(StageClock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(StageClock::now() - t0).count();
}

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_ELAPSED_H
