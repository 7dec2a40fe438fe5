// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/localizer_conversions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace active_jammer_localization
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std_msgs::ColorRGBA rgba(float r, float g, float b, float a)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

/** Blue (low) -> cyan -> yellow -> red (high), t in [0,1]. */
std_msgs::ColorRGBA jet(double t, float alpha)
{
  t = std::clamp(t, 0.0, 1.0);
  return rgba(static_cast<float>(std::clamp(2.0 * t - 0.5, 0.0, 1.0)),
              static_cast<float>(t < 0.75 ? std::clamp(2.0 * t, 0.0, 1.0) : 4.0 * (1.0 - t)),
              static_cast<float>(std::clamp(1.0 - 2.0 * t, 0.0, 1.0)), alpha);
}

void checkSize(const world::WorldModel& world, const Eigen::VectorXd& values, const char* what)
{
  if (static_cast<std::size_t>(values.size()) != world.feasibleSet().size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(values.size()) +
                                " values, the feasible set has " + std::to_string(world.feasibleSet().size()) +
                                " cells");
}

visualization_msgs::Marker newMarker(const std::string& frame_id, const ros::Time& stamp, const std::string& ns,
                                     int id, int type)
{
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

void loadLocalizerParams(const ParamReader& r, localization::LocalizerParams& p)
{
  p = localization::profileByName(r.get<std::string>("profile"));
  p.noise_variance_db2 = r.getOptional<double>("noise_variance");
  p.acquisition = r.get<std::string>("acquisition");
  p.kappa = r.get<double>("kappa");
  p.budget_steps = r.get<double>("budget_steps");
  p.seed = static_cast<unsigned int>(r.get<int>("seed"));
  std::string mean;
  if (r.override("mean", mean))
    p.mean = localization::meanKindFromString(mean);
  r.override("floor_noise", p.floor_noise);
  r.override("floor_band_db", p.floor_band_db);
  r.override("floor_noise_factor", p.floor_noise_factor);
  r.override("restarts", p.restarts);
  r.override("warm_restarts", p.warm_restarts);
  r.override("refit_every", p.refit_every);
  r.override("refit_growth", p.refit_growth);
  r.override("refit_cold", p.refit_cold);
  r.override("max_fit_iterations", p.max_fit_iterations);
  r.override("warm_max_fit_iterations", p.warm_max_fit_iterations);
  r.override("exploit", p.exploit);
  r.override("exploit_radius", p.exploit_radius_m);
  r.override("region_beta", p.region_beta);
  r.override("local_every", p.local_every);
  r.override("local_radius", p.local_radius_m);
  r.override("local_patience", p.local_patience);
  r.override("stop_window", p.stop_window);
  r.override("stop_radius", p.stop_radius_m);
  r.override("stop_region", p.stop_region_m);
  p.max_jammers = r.get<int>("max_jammers");
  r.override("search_jammers", p.search_jammers);
  p.search_evidence_db = r.get<double>("search_evidence");
  p.search_evidence_patience = r.get<int>("search_evidence_patience");
  p.search_scan_gain = r.get<double>("search_scan_gain");
  p.team_hallucinations = r.get<int>("team_hallucinations");
  localization::validate(p);
}

nav_msgs::MapMetaData toMapMetaData(const world::WorldModel& world, const ros::Time& stamp, double z)
{
  const world::GridGeometry& g = world.geometry();
  nav_msgs::MapMetaData info;
  info.map_load_time = stamp;
  info.resolution = static_cast<float>(g.resolution);
  info.width = static_cast<std::uint32_t>(g.nx);
  info.height = static_cast<std::uint32_t>(g.ny);
  info.origin.position.x = g.origin_x;
  info.origin.position.y = g.origin_y;
  info.origin.position.z = z;
  info.origin.orientation.w = 1.0;
  return info;
}

FloatGrid toFloatGrid(const world::WorldModel& world, const Eigen::VectorXd& values, const std::string& layer,
                      const std::string& unit, const std::string& frame_id, const ros::Time& stamp,
                      GridEncoding encoding)
{
  checkSize(world, values, "toFloatGrid");
  const world::GridGeometry& g = world.geometry();
  const world::FeasibleSet& F = world.feasibleSet();
  FloatGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info = toMapMetaData(world, stamp);
  msg.layer = layer;
  msg.unit = unit;
  if (encoding == GridEncoding::kFeasibleFloat)
  {
    msg.feasible32.resize(F.size());
    for (std::size_t k = 0; k < F.size(); ++k)
      msg.feasible32[k] = static_cast<float>(values[static_cast<Eigen::Index>(k)]);
    return msg;
  }
  msg.data.assign(g.cellCount(), kNaN);
  for (std::size_t k = 0; k < F.size(); ++k)
    msg.data[g.linear(F.cell(k))] = values[static_cast<Eigen::Index>(k)];
  return msg;
}

bool fromFloatGrid(const world::WorldModel& world, const FloatGrid& grid, Eigen::VectorXd& values, std::string& error)
{
  const world::GridGeometry& g = world.geometry();
  const world::FeasibleSet& F = world.feasibleSet();
  const bool compact = grid.data.empty() && !grid.feasible32.empty();
  if (compact && grid.feasible32.size() != F.size())
  {
    error = "feasible32 has " + std::to_string(grid.feasible32.size()) + " values, the scenario's F has " +
            std::to_string(F.size()) + " cells (another scenario or obstacle_min_height?)";
    return false;
  }
  if (static_cast<int>(grid.info.width) != g.nx || static_cast<int>(grid.info.height) != g.ny ||
      (!compact && grid.data.size() != g.cellCount()))
  {
    error = "grid is " + std::to_string(grid.info.width) + " x " + std::to_string(grid.info.height) + " with " +
            std::to_string(grid.data.size()) + " values, the scenario grid is " + std::to_string(g.nx) + " x " +
            std::to_string(g.ny);
    return false;
  }
  const double tol = 1e-3;
  if (std::abs(grid.info.resolution - g.resolution) > tol || std::abs(grid.info.origin.position.x - g.origin_x) > tol ||
      std::abs(grid.info.origin.position.y - g.origin_y) > tol)
  {
    error = "grid resolution/origin (" + std::to_string(grid.info.resolution) + ", " +
            std::to_string(grid.info.origin.position.x) + ", " + std::to_string(grid.info.origin.position.y) +
            ") differ from the scenario's";
    return false;
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(F.size()));
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const double v = compact ? grid.feasible32[k] : grid.data[g.linear(F.cell(k))];
    if (!std::isfinite(v))
    {
      error = "non-finite value at feasible cell (" + std::to_string(F.cell(k).i) + ", " +
              std::to_string(F.cell(k).j) + ")";
      return false;
    }
    out[static_cast<Eigen::Index>(k)] = v;
  }
  values = std::move(out);
  return true;
}

nav_msgs::OccupancyGrid toDisplayGrid(const world::WorldModel& world, const Eigen::VectorXd& values,
                                      const std::string& layer, const std::string& unit, const std::string& frame_id,
                                      const ros::Time& stamp, double z, GridScale& scale)
{
  checkSize(world, values, "toDisplayGrid");
  const world::GridGeometry& g = world.geometry();
  const world::FeasibleSet& F = world.feasibleSet();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if (std::isfinite(values[k]))
    {
      lo = std::min(lo, values[k]);
      hi = std::max(hi, values[k]);
    }
  if (!std::isfinite(lo))
    lo = hi = 0.0;
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info = toMapMetaData(world, stamp, z);
  msg.data.assign(g.cellCount(), -1);
  const double span = hi - lo;
  for (std::size_t k = 0; k < F.size(); ++k)
  {
    const double v = values[static_cast<Eigen::Index>(k)];
    if (!std::isfinite(v))
      continue;
    const double t = span > 0.0 ? (v - lo) / span : 0.0;
    msg.data[g.linear(F.cell(k))] = static_cast<std::int8_t>(std::lround(100.0 * std::clamp(t, 0.0, 1.0)));
  }
  scale.header = msg.header;
  scale.layer = layer;
  scale.unit = unit;
  scale.min = lo;
  scale.max = hi;
  return msg;
}

geometry_msgs::Point cellCenter(const world::GridGeometry& geometry, const world::Cell& cell, double z)
{
  geometry_msgs::Point p;
  p.x = geometry.centerX(cell.i);
  p.y = geometry.centerY(cell.j);
  p.z = z;
  return p;
}

nav_msgs::Path toPath(const world::GridGeometry& geometry, const std::vector<world::Cell>& cells,
                      const std::string& frame_id, const ros::Time& stamp)
{
  nav_msgs::Path path;
  path.header.frame_id = frame_id;
  path.header.stamp = stamp;
  path.poses.reserve(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    ps.pose.position = cellCenter(geometry, cells[k]);
    // Heading towards the next cell (the last pose keeps the previous heading).
    const std::size_t a = k + 1 < cells.size() ? k : (k > 0 ? k - 1 : k);
    const std::size_t b = k + 1 < cells.size() ? k + 1 : k;
    const double yaw =
        std::atan2(static_cast<double>(cells[b].j - cells[a].j), static_cast<double>(cells[b].i - cells[a].i));
    ps.pose.orientation.z = std::sin(0.5 * yaw);
    ps.pose.orientation.w = std::cos(0.5 * yaw);
    path.poses.push_back(ps);
  }
  return path;
}

geometry_msgs::TransformStamped toPlanarTransform(const std::string& frame_id, const std::string& child, double x,
                                                  double y, double yaw, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = frame_id;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.rotation.z = std::sin(0.5 * yaw);
  t.transform.rotation.w = std::cos(0.5 * yaw);
  return t;
}

JammerEstimate toEstimateMsg(const localization::Estimates& e, double boe_rss_dbm, long readings, int update,
                             const std::string& frame_id, const ros::Time& stamp)
{
  JammerEstimate msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.sme.x = e.sme.x;
  msg.sme.y = e.sme.y;
  msg.sme_valid = e.sme.valid;
  msg.boe.x = e.boe.x;
  msg.boe.y = e.boe.y;
  msg.boe_valid = e.boe.valid;
  msg.boe_rss_dbm = boe_rss_dbm;
  msg.theta.x = e.theta.x;
  msg.theta.y = e.theta.y;
  msg.theta_valid = e.theta.valid;
  msg.region_radius_m = e.region_radius_m;
  msg.region_cells = static_cast<std::uint32_t>(e.region.size());
  msg.stop = e.stop;
  msg.readings = static_cast<std::uint32_t>(std::max(0L, readings));
  msg.update = static_cast<std::uint32_t>(std::max(0, update));
  for (const localization::JammerEstimate& j : e.jammers)
  {
    Jammer m;
    m.boe.x = j.boe.x;
    m.boe.y = j.boe.y;
    m.sme.x = j.sme.x;
    m.sme.y = j.sme.y;
    m.peak_dbm = j.peak_dbm;
    m.prominence_db = j.prominence_db;
    m.region_radius_m = j.region_radius_m;
    m.confidence = j.confidence;
    msg.jammers.push_back(m);
  }
  return msg;
}

geometry_msgs::PoseArray toJammerPoses(const localization::Estimates& e, const std::string& frame_id,
                                       const ros::Time& stamp, double z)
{
  geometry_msgs::PoseArray poses;
  poses.header.frame_id = frame_id;
  poses.header.stamp = stamp;
  for (const localization::JammerEstimate& j : e.jammers)
  {
    geometry_msgs::Pose p;
    p.position.x = j.boe.x;
    p.position.y = j.boe.y;
    p.position.z = z;
    p.orientation.w = 1.0;
    poses.poses.push_back(p);
  }
  return poses;
}

visualization_msgs::MarkerArray estimateMarkers(const world::WorldModel& world,
                                                const localization::Estimates& estimates,
                                                const std::vector<world::Reading>& readings, const std::string& frame_id,
                                                const ros::Time& stamp, const EstimateMarkerParams& params)
{
  const world::GridGeometry& g = world.geometry();
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear = newMarker(frame_id, stamp, "", 0, visualization_msgs::Marker::SPHERE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  // Readings coloured by value over their own range.
  if (!readings.empty())
  {
    auto m = newMarker(frame_id, stamp, "readings", 0, visualization_msgs::Marker::SPHERE_LIST);
    m.scale.x = m.scale.y = m.scale.z = params.reading_size;
    double lo = readings.front().rss_dbm, hi = lo;
    for (const world::Reading& r : readings)
    {
      lo = std::min(lo, r.rss_dbm);
      hi = std::max(hi, r.rss_dbm);
    }
    for (const world::Reading& r : readings)
    {
      geometry_msgs::Point p;
      p.x = r.x;
      p.y = r.y;
      p.z = params.z;
      m.points.push_back(p);
      m.colors.push_back(jet(hi > lo ? (r.rss_dbm - lo) / (hi - lo) : 0.5, 1.0f));
    }
    out.markers.push_back(m);
  }

  // Credible region: the cells whose UCB reaches the best LCB.
  if (!estimates.region.empty())
  {
    auto m = newMarker(frame_id, stamp, "credible_region", 0, visualization_msgs::Marker::CUBE_LIST);
    m.scale.x = m.scale.y = g.resolution;
    m.scale.z = 0.2;
    m.color = rgba(1.0f, 1.0f, 1.0f, params.region_alpha);
    for (int k : estimates.region)
      m.points.push_back(cellCenter(g, world.feasibleSet().cell(static_cast<std::size_t>(k)), 0.15));
    out.markers.push_back(m);
  }

  struct Item
  {
    const localization::Estimate* e;
    const char* name;
    std_msgs::ColorRGBA color;
  };
  const Item items[] = {{&estimates.sme, "SME", rgba(1.0f, 0.1f, 0.1f, 1.0f)},
                        {&estimates.boe, "BOE", rgba(1.0f, 0.6f, 0.0f, 1.0f)},
                        {&estimates.theta, "theta", rgba(0.9f, 0.2f, 0.9f, 1.0f)}};
  int id = 0;
  for (const Item& it : items)
  {
    if (!it.e->valid)
      continue;
    auto s = newMarker(frame_id, stamp, "estimates", id++, visualization_msgs::Marker::SPHERE);
    s.pose.position.x = it.e->x;
    s.pose.position.y = it.e->y;
    s.pose.position.z = params.z + 0.5 * params.estimate_size;
    s.scale.x = s.scale.y = s.scale.z = params.estimate_size;
    s.color = it.color;
    out.markers.push_back(s);
    auto t = newMarker(frame_id, stamp, "estimate_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING);
    t.pose.position = s.pose.position;
    t.pose.position.z += params.estimate_size;
    t.scale.z = 0.8 * params.estimate_size;
    t.color = it.color;
    t.text = it.name;
    out.markers.push_back(t);
  }
  // Every jammer of the list (BOE), one colour each (golden-ratio hues: distinct for any count), labelled J1, J2, ...
  for (std::size_t k = 0; k < estimates.jammers.size(); ++k)
  {
    const localization::JammerEstimate& j = estimates.jammers[k];
    const double hue = std::fmod(0.61803398875 * static_cast<double>(k), 1.0);
    const std_msgs::ColorRGBA color = jet(hue, 1.0f);
    auto s = newMarker(frame_id, stamp, "jammers", static_cast<int>(2 * k), visualization_msgs::Marker::CYLINDER);
    s.pose.position.x = j.boe.x;
    s.pose.position.y = j.boe.y;
    s.pose.position.z = params.z + params.estimate_size;
    s.scale.x = s.scale.y = 1.5 * params.estimate_size;
    s.scale.z = 2.0 * params.estimate_size;
    s.color = color;
    s.color.a = 0.7f;
    out.markers.push_back(s);
    auto t = newMarker(frame_id, stamp, "jammer_labels", static_cast<int>(2 * k + 1),
                       visualization_msgs::Marker::TEXT_VIEW_FACING);
    t.pose.position = s.pose.position;
    t.pose.position.z += 1.5 * params.estimate_size;
    t.scale.z = 0.8 * params.estimate_size;
    t.color = color;
    t.text = "J" + std::to_string(k + 1);
    out.markers.push_back(t);
  }
  return out;
}

}  // namespace active_jammer_localization
