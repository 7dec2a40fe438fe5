// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_MAKE_ACQUISITION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_MAKE_ACQUISITION_H

#include <string>

#include "active_jammer_localization/acquisition/acquisition_function.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Acquisition function by name: "ucb" (kappa), "ei", "pi" (xi = 0), "thompson" (seed).
 * @throw std::invalid_argument on an unknown name (the message lists the known ones)
 */
AcquisitionFunctionPtr makeAcquisition(const std::string& name, double kappa = 2.0, unsigned int seed = 1);

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_MAKE_ACQUISITION_H
