// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PARALLEL_FOR_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PARALLEL_FOR_H

#include <cstddef>
#include <functional>

namespace active_jammer_localization
{
namespace evaluation
{
/**
 * @brief Run task(i) once for every i in [0, count) on min(jobs, count) threads (at least one), indices handed out
 *        in increasing order. A task writes its result by index, so results do not depend on `jobs`.
 *
 * When a task throws, no further index is started; the threads finish their current task and the first exception
 * is rethrown here after all have joined.
 */
void parallelFor(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PARALLEL_FOR_H
