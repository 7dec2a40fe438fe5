// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_HEIGHT_FEATURE_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_HEIGHT_FEATURE_H

#include <vector>

#include "active_jammer_localization/world/grid_geometry.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
namespace world
{
/**
 * @brief Raw (un-normalised) building-height feature per cell [m].
 * @param[in] heights building height per cell [m], raster order
 * @param[in] kind NeighbourhoodMax: max height over cells whose centre is within radius_m; Blurred: Gaussian
 *            blur with sigma = radius_m / 2 (separable, borders renormalised); Literal: heights itself
 * @throw std::invalid_argument when heights.size() != geometry.cellCount() or radius_m < 0
 */
std::vector<double> heightFeatureRaster(const GridGeometry& geometry, const std::vector<float>& heights,
                                        HeightFeature kind, double radius_m);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_HEIGHT_FEATURE_H
