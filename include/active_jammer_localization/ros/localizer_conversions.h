// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ROS_LOCALIZER_CONVERSIONS_H
#define ACTIVE_JAMMER_LOCALIZATION_ROS_LOCALIZER_CONVERSIONS_H

#include <active_jammer_localization/FloatGrid.h>
#include <active_jammer_localization/GridScale.h>
#include <active_jammer_localization/JammerEstimate.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/node_handle.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "active_jammer_localization/localization/jammer_localizer.h"
#include "active_jammer_localization/localization/localizer_params.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/world/reading.h"
#include "active_jammer_localization/world/world_model.h"

namespace active_jammer_localization
{
/**
 * @brief Fill LocalizerParams from gp_mapper's private parameters (parameter_table.h): `profile` (best|paper) first,
 *        then the plain keys (noise_variance, acquisition, kappa, budget_steps, seed), then every profile key that is
 *        set (mean, floor_noise, ..., stop_region) overrides the profile's value. gp_mapper does not plan, so the
 *        planner's keys (strategy, lambdas, connectivity, readings_per_iteration) are not among them.
 * @throw std::invalid_argument naming the parameter (or validate()'s message)
 */
void loadLocalizerParams(const ParamReader& reader, localization::LocalizerParams& params);

/** @brief Grid metadata of the world (width nx, height ny, resolution, origin = lower-left corner at height z). */
nav_msgs::MapMetaData toMapMetaData(const world::WorldModel& world, const ros::Time& stamp, double z = 0.0);

/** @brief How toFloatGrid() carries the values. */
enum class GridEncoding
{
  kFullGrid,       //!< `data`: float64 per grid cell, NaN outside F (the planner link of one robot, rviz tools)
  kFeasibleFloat,  //!< `feasible32`: float32 per F cell (a team robot's map: about 1/5 of the bytes on a city map)
};

/**
 * @brief An F-indexed vector as a FloatGrid (geometry of the world's grid).
 * @throw std::invalid_argument when values.size() != |F|
 */
FloatGrid toFloatGrid(const world::WorldModel& world, const Eigen::VectorXd& values, const std::string& layer,
                      const std::string& unit, const std::string& frame_id, const ros::Time& stamp,
                      GridEncoding encoding = GridEncoding::kFullGrid);

/**
 * @brief The F-indexed values of a FloatGrid whose geometry matches the world's (either encoding).
 * @param[out] error why not (size, resolution or origin mismatch, a feasible32 size other than |F|, non-finite
 *             value on an F cell)
 * @return false (values untouched) on a mismatch
 */
bool fromFloatGrid(const world::WorldModel& world, const FloatGrid& grid, Eigen::VectorXd& values,
                   std::string& error);

/**
 * @brief An F-indexed vector as a display grid: occupancy 0..100 linear between the vector's min and max over F
 *        (all 0 when constant), -1 outside F. The scale message says which values 0 and 100 stand for.
 * @param[in] z height of the grid plane [m] (keeps stacked layers apart in rviz)
 * @throw std::invalid_argument when values.size() != |F|
 */
nav_msgs::OccupancyGrid toDisplayGrid(const world::WorldModel& world, const Eigen::VectorXd& values,
                                      const std::string& layer, const std::string& unit, const std::string& frame_id,
                                      const ros::Time& stamp, double z, GridScale& scale);

/** @brief Map-frame point of a cell centre at height z [m]. */
geometry_msgs::Point cellCenter(const world::GridGeometry& geometry, const world::Cell& cell, double z = 0.0);

/** @brief Cells as a nav_msgs/Path of cell centres (orientation along the direction of travel). */
nav_msgs::Path toPath(const world::GridGeometry& geometry, const std::vector<world::Cell>& cells,
                      const std::string& frame_id, const ros::Time& stamp);

/** @brief A robot pose on the ground plane as a transform frame_id -> child: (x, y) [m], heading yaw [rad]. */
geometry_msgs::TransformStamped toPlanarTransform(const std::string& frame_id, const std::string& child, double x,
                                                  double y, double yaw, const ros::Time& stamp);

/** @brief The localizer's estimates as a JammerEstimate message (the single estimate and the jammer list). */
JammerEstimate toEstimateMsg(const localization::Estimates& estimates, double boe_rss_dbm, long readings, int update,
                             const std::string& frame_id, const ros::Time& stamp);

/** @brief The jammer list's BOE positions at height z [m] (rviz's PoseArray display; identity orientation). */
geometry_msgs::PoseArray toJammerPoses(const localization::Estimates& estimates, const std::string& frame_id,
                                       const ros::Time& stamp, double z);

/** @brief How estimateMarkers() draws. */
struct EstimateMarkerParams
{
  double reading_size = 1.2;   //!< sphere diameter of a reading [m]
  double estimate_size = 3.0;  //!< sphere diameter of an estimate [m]
  double z = 1.5;              //!< height of readings and estimates [m]
  float region_alpha = 0.35f;  //!< opacity of the credible-region cells
};

/**
 * @brief Markers: the SME (red), BOE (orange) and theta (magenta) estimates with text labels, the credible region
 *        (CUBE_LIST of its cells), the readings (SPHERE_LIST coloured blue -> red by value) and every jammer of the
 *        list (namespace `jammers`, a cylinder at its BOE, one colour each, labels J1, J2, ...). Starts with a
 *        DELETEALL so that each publication replaces the previous one.
 */
visualization_msgs::MarkerArray estimateMarkers(const world::WorldModel& world,
                                                const localization::Estimates& estimates,
                                                const std::vector<world::Reading>& readings, const std::string& frame_id,
                                                const ros::Time& stamp,
                                                const EstimateMarkerParams& params = EstimateMarkerParams());

}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ROS_LOCALIZER_CONVERSIONS_H
