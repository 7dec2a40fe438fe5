// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/ros/parameter_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "active_jammer_localization/planning/planner_factory.h"

namespace active_jammer_localization
{
namespace
{
/** Fluent construction of the table's specs. */
class Spec
{
public:
  Spec(const char* key, unsigned nodes, ParamType type, const char* doc)
  {
    s_.key = key;
    s_.nodes = nodes;
    s_.type = type;
    s_.doc = doc;
  }
  Spec& def(ParamValue v)
  {
    s_.default_value = std::move(v);
    return *this;
  }
  Spec& required()
  {
    s_.required = true;
    return *this;
  }
  Spec& profile(ParamValue best)
  {
    s_.profile = true;
    return def(std::move(best));
  }
  Spec& atLeast(double v)
  {
    s_.min = v;
    return *this;
  }
  Spec& above(double v)
  {
    s_.min = v;
    s_.min_open = true;
    return *this;
  }
  Spec& atMost(double v)
  {
    s_.max = v;
    return *this;
  }
  Spec& inf()
  {
    s_.allow_inf = true;
    return *this;
  }
  Spec& list()
  {
    s_.list = true;
    return *this;
  }
  Spec& oneOf(std::vector<std::string> c)
  {
    s_.choices = std::move(c);
    return *this;
  }
  Spec& unit(const char* u)
  {
    s_.unit = u;
    return *this;
  }
  operator ParamSpec() const { return s_; }

private:
  ParamSpec s_;
};

constexpr unsigned kLocalizerNodes = kGpMapper | kAucbPlanner;
constexpr ParamType kBool = ParamType::kBool;
constexpr ParamType kInt = ParamType::kInt;
constexpr ParamType kDouble = ParamType::kDouble;
constexpr ParamType kString = ParamType::kString;

std::vector<ParamSpec> buildTable()
{
  const std::vector<std::string> planners = planning::geometricPlannerNames();
  return {
      // --- Shared by several nodes: one description, one default ---
      Spec("scenario",
           kGpMapper | kAucbPlanner | kMapPublisher | kFieldSimulator | kCrowdSimulator | kLatencyProbe |
               kReadingStreamer,
           kString, "Scenario directory (containing scenario.yaml) or the YAML file itself; the launch files set it")
          .required(),
      Spec("frame_id", kGpMapper | kAucbPlanner | kMapPublisher, kString,
           "Map frame of every output; absent = the scenario's frame_id (usually map)"),
      Spec("robot_frame", kGpMapper | kAucbPlanner | kAgentSimulator, kString,
           "Robot frame, looked up in the map frame with tf2 (gp_mapper: where the robot is for the local "
           "exploitation step; aucb_planner: the plan's start)")
          .def(std::string("base_link")),
      Spec("tf_timeout", kLocalizerNodes, kDouble,
           "How long to wait for a tf2 transform (gp_mapper: a reading's frame at its stamp; aucb_planner: the "
           "robot pose)")
          .def(0.2)
          .atLeast(0.0)
          .unit("s"),
      Spec("obstacle_min_height", kGpMapper | kAucbPlanner | kMapPublisher, kDouble,
           "A cell is an obstacle when its building height exceeds this; the same value for every node")
          .def(0.5)
          .atLeast(0.0)
          .unit("m"),
      Spec("seed", kGpMapper | kAucbPlanner | kFieldSimulator | kCrowdSimulator | kLatencyProbe | kReadingStreamer,
           kInt,
           "Seed of the node's random choices (gp_mapper: GP restarts and Thompson sampling; aucb_planner: rm/ris; "
           "simulators: noise and cells); same seed and inputs, same outputs")
          .def(1)
          .atLeast(0),
      Spec("budget_steps", kLocalizerNodes, kDouble,
           "delta: a plan is cut after this many grid steps (aucb_planner: the path; gp_mapper: the reach of the "
           "local exploitation step); .inf = no cut")
          .def(50.0)
          .atLeast(1.0)
          .inf()
          .unit("steps"),

      // --- gp_mapper ---
      Spec("min_batch", kGpMapper, kInt, "Update the model (and publish) after this many new accepted readings")
          .def(1)
          .atLeast(1),
      Spec("min_readings", kGpMapper, kInt, "Readings needed before the first update").def(3).atLeast(1),
      Spec("max_wait", kGpMapper, kDouble, "A partial batch is ingested after waiting this long")
          .def(2.0)
          .above(0.0)
          .unit("s"),
      Spec("batching", kGpMapper, kString,
           "queued: an update ingests every reading queued since the last one (at least min_batch), so the node "
           "never falls behind; fixed: exactly min_batch readings per update (the same readings give the same updates "
           "whatever their timing, but the queue grows when readings come faster than updates)")
          .def(std::string("queued"))
          .oneOf({"queued", "fixed"}),
      Spec("reading_queue_size", kGpMapper, kInt,
           "Subscriber queue of readings: holds the readings that arrive while the callback thread is busy (a "
           "service call, a tf2 wait)")
          .def(10000)
          .atLeast(1)
          .unit("messages"),
      Spec("max_reading_age", kGpMapper, kDouble,
           "Readings stamped longer ago than this are refused (counted in rejected_stamp): a bag played without "
           "--clock and use_sim_time, a receiver with a wrong clock; .inf = no check")
          .def(300.0)
          .atLeast(0.0)
          .inf()
          .unit("s"),
      Spec("max_reading_future", kGpMapper, kDouble,
           "Readings stamped further than this ahead of now are refused (rejected_stamp): clock skew between "
           "machines beyond this; .inf = no check")
          .def(5.0)
          .atLeast(0.0)
          .inf()
          .unit("s"),
      Spec("duplicate_window", kGpMapper, kInt,
           "A reading bit-identical (stamp, map position, value, variance) to one of the last this many accepted "
           "ones is refused (rejected_duplicate): a bag played twice; 0 = no check")
          .def(100000)
          .atLeast(0)
          .unit("readings"),
      Spec("timing_window", kGpMapper, kInt, "~status and /diagnostics report p95 and max update time over this many updates")
          .def(100)
          .atLeast(1)
          .unit("updates"),
      Spec("diag_queue_warn", kGpMapper, kInt,
           "/diagnostics WARN when more accepted readings than this wait in the node's queue for an update")
          .def(250)
          .atLeast(1)
          .unit("readings"),
      Spec("diag_update_warn", kGpMapper, kDouble, "/diagnostics WARN when the last update took longer than this")
          .def(1.0)
          .above(0.0)
          .unit("s"),
      Spec("diag_fit_failures_error", kGpMapper, kInt,
           "/diagnostics ERROR after this many consecutive hyperparameter refits failed (an update that throws is an "
           "ERROR at once)")
          .def(3)
          .atLeast(1),
      Spec("log_readings", kGpMapper, kBool, "Append every accepted reading (and update/reset marks) to the reading log")
          .def(true),
      Spec("reading_log", kGpMapper, kString,
           "Reading log path; absent = $ROS_HOME/active_jammer_localization/<node>_readings.csv (ROS_HOME = ~/.ros)"),
      Spec("resume_from", kGpMapper, kString,
           "Replay this reading log or ~save file at start (its events after the last reset); absent = start "
           "empty. With the reading log's own path the node continues where it stopped"),
      Spec("save_path", kGpMapper, kString, "Default file of ~save and ~load; absent = <reading_log>.save"),
      Spec("display_z", kGpMapper, kDouble, "Height of the display grids (above the obstacle map in rviz)")
          .def(0.05)
          .unit("m"),
      Spec("marker_reading_size", kGpMapper, kDouble, "Sphere diameter of a reading marker")
          .def(1.2)
          .above(0.0)
          .unit("m"),
      Spec("marker_estimate_size", kGpMapper, kDouble, "Sphere diameter of an estimate marker")
          .def(3.0)
          .above(0.0)
          .unit("m"),
      Spec("profile", kGpMapper, kString,
           "Localizer profile: best (ours) or paper (the paper's loop); the profile keys below default to it")
          .def(std::string("best"))
          .oneOf({"best", "paper"}),
      Spec("noise_variance", kGpMapper, kDouble,
           "Measurement noise variance sigma^2 of the model; absent = the scenario's measurement.noise_variance")
          .above(0.0)
          .unit("dB^2"),
      Spec("acquisition", kGpMapper, kString, "Acquisition function")
          .def(std::string("ucb"))
          .oneOf({"ucb", "ei", "pi", "thompson"}),
      Spec("kappa", kGpMapper, kDouble, "UCB exploration weight kappa (paper: 2)").def(2.0).atLeast(0.0),
      Spec("mean", kGpMapper, kString, "GP prior mean")
          .profile(std::string("zero"))
          .oneOf({"zero", "constant", "log_distance"}),
      Spec("floor_noise", kGpMapper, kBool,
           "Readings within floor_band_db of the scenario's receiver floor get floor_noise_factor x noise")
          .profile(true),
      Spec("floor_band_db", kGpMapper, kDouble, "Band above the floor of floor_noise").profile(3.2).atLeast(0.0).unit("dB"),
      Spec("floor_noise_factor", kGpMapper, kDouble, "Noise factor of floor readings").profile(10.0).atLeast(1.0),
      Spec("restarts", kGpMapper, kInt, "Random restarts of a cold hyperparameter fit").profile(3).atLeast(0),
      Spec("warm_restarts", kGpMapper, kInt, "Random restarts of a warm refit").profile(1).atLeast(0),
      Spec("refit_every", kGpMapper, kInt, "Re-optimise the hyperparameters at least every k-th update")
          .profile(10)
          .atLeast(1),
      Spec("refit_growth", kGpMapper, kDouble, "Also refit when the data grew by this fraction since the last refit (0 = off)")
          .profile(0.2)
          .atLeast(0.0),
      Spec("refit_cold", kGpMapper, kBool, "Refits start from the initial hyperparameters (true) or the last optimum")
          .profile(false),
      Spec("max_fit_iterations", kGpMapper, kInt, "L-BFGS-B iterations per start of a cold fit").profile(100).atLeast(1),
      Spec("warm_max_fit_iterations", kGpMapper, kInt, "L-BFGS-B iterations per start of a warm refit")
          .profile(50)
          .atLeast(1),
      Spec("exploit", kGpMapper, kBool, "Exploitation step: target the small credible region's best cell").profile(true),
      Spec("exploit_radius", kGpMapper, kDouble, "Radius of the exploitation disc around the SME estimate")
          .profile(12.0)
          .atLeast(0.0)
          .unit("m"),
      Spec("region_beta", kGpMapper, kDouble, "Credible region: mu + beta sigma >= max(mu - beta sigma)")
          .profile(2.0)
          .atLeast(0.0),
      Spec("local_every", kGpMapper, kInt, "Local exploitation step every k-th plan (0 = off)").profile(1).atLeast(0),
      Spec("local_radius", kGpMapper, kDouble, "Radius of the local exploitation step around the SME estimate")
          .profile(12.0)
          .atLeast(0.0)
          .unit("m"),
      Spec("local_patience", kGpMapper, kInt,
           "Give a peak up after this many local steps without a new best reading (0 = never)")
          .profile(0)
          .atLeast(0),
      Spec("stop_window", kGpMapper, kInt, "Stop rule: SME within stop_radius for this many updates").profile(10).atLeast(1),
      Spec("stop_radius", kGpMapper, kDouble, "Stop rule: SME radius").profile(4.0).atLeast(0.0).unit("m"),
      Spec("stop_region", kGpMapper, kDouble, "Stop rule: largest credible region radius").profile(6.0).atLeast(0.0).unit("m"),
      Spec("max_jammers", kGpMapper, kInt,
           "Most jammer estimates the localizer reports per update (0 when every reading is at the floor)")
          .def(4)
          .atLeast(1),
      Spec("search_jammers", kGpMapper, kBool,
           "Keep searching for further jammers once the first estimate is measured out (docs/LOCALIZATION.md)")
          .profile(true),
      Spec("search_evidence", kGpMapper, kDouble,
           "The search goes first to the unread cell of largest unexplained UCB among those whose posterior mean "
           "comes within this far of the floor and lobe tests, a bump the readings show (docs/LOCALIZATION.md); "
           "far below 0: off")
          .def(5.0)
          .unit("dB"),
      Spec("search_evidence_patience", kGpMapper, kInt,
           "Give that preference up after this many search plans on such cells that brought neither a new best "
           "reading nor a new estimate, until one comes (0 = never)")
          .def(25)
          .atLeast(0),
      Spec("search_scan_gain", kGpMapper, kDouble,
           "Before those, the search goes to the cell where one more jammer would explain the readings' excess over "
           "the found jammers' fitted envelopes best, when that lowers the sum of squared excesses by at least this "
           "many nominal noise variances (0 = off)")
          .def(25.0)
          .atLeast(0.0),
      Spec("robots", kGpMapper, kString,
           "A team sharing this model: robot names (YAML list, or one comma-separated string); each robot's pose is "
           "<name>/<robot_frame>, its acquisition map and target go to <name>/acquisition_raw for its own "
           "aucb_planner (docs/ROS.md \"Teams\"); absent = one robot at robot_frame")
          .list(),
      Spec("coordination", kGpMapper, kString,
           "Teams: coordinated (each robot plans around the targets of the robots before it: hallucinated readings, "
           "never the same target) or independent (every robot plans alone on the model)")
          .def(std::string("coordinated"))
          .oneOf({"coordinated", "independent"}),
      Spec("team_hallucinations", kGpMapper, kInt,
           "Teams: hallucinated readings per committed robot (gp_mapper commits the target only)")
          .def(8)
          .atLeast(1),

      // --- aucb_planner ---
      Spec("strategy", kAucbPlanner, kString,
           "aucb (A-UCB*, paper), aucb_inf (no budget cut), rm (random 4-neighbour walk), ris (random i.i.d. cells, "
           "no path)")
          .def(std::string("aucb"))
          .oneOf({"aucb", "aucb_inf", "rm", "ris"}),
      Spec("planner", kAucbPlanner, kString,
           "OMPL planner of aucb/aucb_inf, on the A-UCB* objective: AUCBStar (exact A* on the grid, paper) or a "
           "sampling planner for comparison")
          .def(std::string(planning::kAucbStarName))
          .oneOf(planners),
      Spec("planner_time_limit", kAucbPlanner, kDouble, "Time a sampling planner gets per plan (AUCBStar: no limit)")
          .def(1.0)
          .above(0.0)
          .unit("s"),
      Spec("replan", kAucbPlanner, kString,
           "arrival: plan when a new map is in and the robot reached the end of the last plan; every_map: on every "
           "new map")
          .def(std::string("arrival"))
          .oneOf({"arrival", "every_map"}),
      Spec("readings_per_iteration", kAucbPlanner, kInt, "b_n: measurement waypoints per plan").def(2).atLeast(1),
      Spec("lambda_len", kAucbPlanner, kDouble,
           "A-UCB* edge cost (lambda_len - lambda_info * a~) * |x - x'|: travel weight, > lambda_info")
          .def(1.0)
          .above(0.0)
          .unit("1/m"),
      Spec("lambda_info", kAucbPlanner, kDouble, "A-UCB* information weight").def(0.5).atLeast(0.0).unit("1/m"),
      Spec("connectivity", kAucbPlanner, kInt, "AUCBStar's grid moves: 8 (no corner cutting) or 4")
          .def(8)
          .oneOf({"4", "8"}),
      Spec("goal_tolerance", kAucbPlanner, kDouble,
           "Arrival distance to the end of the plan; absent = 0.75 grid cells")
          .above(0.0)
          .unit("m"),
      Spec("replan_timeout", kAucbPlanner, kDouble,
           "Replan with the newest map anyway when the robot has not arrived after this long")
          .def(60.0)
          .above(0.0)
          .unit("s"),
      Spec("check_rate", kAucbPlanner, kDouble, "How often the arrival is checked").def(10.0).above(0.0).unit("Hz"),

      // --- map_publisher ---
      Spec("octree_resolution", kMapPublisher, kDouble, "OctoMap voxel size; absent = half the grid resolution")
          .above(0.0)
          .unit("m"),
      Spec("publish_buildings", kMapPublisher, kBool, "Build the OctoMap and publish ~buildings").def(true),
      Spec("marker_alpha", kMapPublisher, kDouble, "Opacity of the building markers").def(0.9).atLeast(0.0).atMost(1.0),

      // --- field_simulator ---
      Spec("map_frame", kFieldSimulator, kString,
           "Frame of the pose lookup and of the readings; absent = the scenario's frame_id (usually map)"),
      Spec("base_frame", kFieldSimulator | kReadingStreamer, kString, "Robot frame whose origin is the receiver position")
          .def(std::string("base_link")),
      Spec("rate", kFieldSimulator, kDouble, "Readings per second").def(1.0).above(0.0).unit("Hz"),
      Spec("noise_variance", kFieldSimulator, kDouble,
           "Simulated noise variance (0 = noise-free); absent = the scenario's measurement.noise_variance")
          .atLeast(0.0)
          .unit("dB^2"),
      Spec("field_source", kFieldSimulator, kString,
           "auto (field.csv when the scenario has one, else the built-in model), file or builtin")
          .def(std::string("auto"))
          .oneOf({"auto", "file", "builtin"}),
      Spec("builtin_path_loss_exponent", kFieldSimulator, kDouble,
           "Built-in model (log-distance + loss per building crossed): path-loss exponent gamma (2 = free space)")
          .def(2.0)
          .above(0.0),
      Spec("builtin_wall_loss_db", kFieldSimulator, kDouble, "Built-in model: loss per obstacle on the ray")
          .def(20.0)
          .atLeast(0.0)
          .unit("dB"),
      Spec("builtin_max_walls", kFieldSimulator, kInt, "Built-in model: obstacles beyond this count add no loss")
          .def(3)
          .atLeast(0),

      // --- agent_simulator ---
      Spec("frame_id", kAgentSimulator, kString, "Fixed frame the robot pose is broadcast in").def(std::string("map")),
      Spec("start_x", kAgentSimulator, kDouble, "Start position in frame_id (put it on a street cell)").def(0.0).unit("m"),
      Spec("start_y", kAgentSimulator, kDouble, "Start position in frame_id").def(0.0).unit("m"),
      Spec("start_yaw", kAgentSimulator, kDouble, "Start heading").def(0.0).unit("rad"),
      Spec("speed", kAgentSimulator | kReadingStreamer, kDouble, "Driving speed").def(2.0).above(0.0).unit("m/s"),
      Spec("rate", kAgentSimulator, kDouble, "tf2 broadcast and motion update rate").def(20.0).above(0.0).unit("Hz"),
      Spec("dwell", kAgentSimulator, kDouble, "Pause at every measurement waypoint").def(0.0).atLeast(0.0).unit("s"),

      // --- crowd_simulator, latency_probe (set by the launch files) ---
      Spec("count", kCrowdSimulator, kInt, "Crowdsourced readings D0 (b0), at distinct cells of F").def(35).atLeast(0),
      Spec("wait", kCrowdSimulator, kDouble, "Give up when nobody subscribes within this time").def(60.0).above(0.0).unit("s"),
      Spec("count", kLatencyProbe, kInt, "Readings timed, one at a time").def(40).atLeast(1),
      Spec("warmup", kLatencyProbe, kInt, "Readings sent before timing (D0)").def(35).atLeast(0),
      Spec("waypoints_topic", kLatencyProbe, kString, "The planner's waypoints topic")
          .def(std::string("aucb_planner/waypoints")),
      Spec("status_topic", kLatencyProbe | kReadingStreamer, kString, "gp_mapper's status topic")
          .def(std::string("gp_mapper/status")),

      // --- reading_streamer (the soak harness) ---
      Spec("rate", kReadingStreamer, kDouble, "Readings per second").def(50.0).above(0.0).unit("Hz"),
      Spec("duration", kReadingStreamer, kDouble, "How long to stream").def(30.0).above(0.0).unit("s"),
      Spec("use_tf", kReadingStreamer, kBool,
           "Readings in base_frame at its origin with the pose broadcast on tf2 at each reading's stamp (false: "
           "readings in the map frame, no tf2)")
          .def(true),
      Spec("tf_jitter", kReadingStreamer, kDouble,
           "Standard deviation of Gaussian noise on every broadcast pose (use_tf), per axis")
          .def(0.0)
          .atLeast(0.0)
          .unit("m"),
      Spec("quiet_timeout", kReadingStreamer, kDouble,
           "After streaming, wait at most this long for the mapper to ingest every queued reading")
          .def(120.0)
          .above(0.0)
          .unit("s"),
  };
}

std::size_t editDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string formatNumber(double v)
{
  if (std::isinf(v))
    return v > 0 ? ".inf" : "-.inf";
  std::ostringstream ss;
  ss << v;
  std::string s = ss.str();
  if (s.find_first_of(".e") == std::string::npos)
    s += ".0";  // YAML reads 2 as an int, 2.0 as a float
  return s;
}
}  // namespace

const char* nodeName(unsigned node)
{
  switch (node)
  {
    case kGpMapper:
      return "gp_mapper";
    case kAucbPlanner:
      return "aucb_planner";
    case kMapPublisher:
      return "map_publisher";
    case kFieldSimulator:
      return "field_simulator";
    case kAgentSimulator:
      return "agent_simulator";
    case kCrowdSimulator:
      return "crowd_simulator";
    case kLatencyProbe:
      return "latency_probe";
    case kReadingStreamer:
      return "reading_streamer";
  }
  return "unknown";
}

std::string formatParamValue(const ParamValue& value)
{
  switch (value.index())
  {
    case 0:
      return std::get<bool>(value) ? "true" : "false";
    case 1:
      return std::to_string(std::get<int>(value));
    case 2:
      return formatNumber(std::get<double>(value));
    default:
      return std::get<std::string>(value);
  }
}

std::string ParamSpec::rangeText() const
{
  if (!choices.empty())
  {
    std::string s = "one of: ";
    for (std::size_t k = 0; k < choices.size(); ++k)
      s += (k ? ", " : "") + choices[k];
    return s;
  }
  std::string s;
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi)
    s = "[" + formatNumber(min) + ", " + formatNumber(max) + "]";
  else if (lo)
    s = (min_open ? "> " : ">= ") + (type == ParamType::kInt ? std::to_string(static_cast<int>(min)) : formatNumber(min));
  else if (hi)
    s = "<= " + formatNumber(max);
  if (allow_inf)
    s += s.empty() ? ".inf allowed" : " or .inf";
  return s;
}

std::string ParamSpec::defaultText() const
{
  if (required)
    return "required";
  if (!default_value)
    return "absent";
  if (profile)
    return "profile (best: " + formatParamValue(*default_value) + ")";
  return formatParamValue(*default_value);
}

const std::vector<ParamSpec>& parameterTable()
{
  static const std::vector<ParamSpec> table = buildTable();
  return table;
}

const ParamSpec* findParamSpec(const std::string& key, unsigned node)
{
  for (const ParamSpec& s : parameterTable())
    if ((s.nodes & node) != 0 && s.key == key)
      return &s;
  return nullptr;
}

std::vector<const ParamSpec*> nodeParamSpecs(unsigned node)
{
  std::vector<const ParamSpec*> out;
  for (const ParamSpec& s : parameterTable())
    if ((s.nodes & node) != 0)
      out.push_back(&s);
  return out;
}

std::vector<std::pair<std::string, std::string>> unknownParamKeys(const std::vector<std::string>& names,
                                                                  const std::string& ns, unsigned node)
{
  std::string prefix = ns;
  if (prefix.empty() || prefix.back() != '/')
    prefix += '/';
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& name : names)
  {
    if (name.compare(0, prefix.size(), prefix) != 0)
      continue;
    const std::string key = name.substr(prefix.size());
    if (findParamSpec(key, node) != nullptr)
      continue;
    // The closest key of this node, when it is plausibly a typo (at most a third of the letters differ).
    std::string closest;
    std::size_t best = key.size() / 3 + 1;
    for (const ParamSpec* s : nodeParamSpecs(node))
    {
      const std::size_t d = editDistance(key, s->key);
      if (d < best)
      {
        best = d;
        closest = s->key;
      }
    }
    out.emplace_back(key, closest);
  }
  return out;
}

}  // namespace active_jammer_localization
