// SPDX-License-Identifier: BSD-3-Clause
// The parameter table against the core defaults, config/<node>.yaml and docs/ROS.md (no ROS master needed).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "active_jammer_localization/field/propagation_model.h"
#include "active_jammer_localization/localization/localizer_params.h"
#include "active_jammer_localization/planning/sampling_strategy.h"
#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/ros/parameter_table.h"
#include "active_jammer_localization/world/world_model.h"

namespace ajl = active_jammer_localization;
using ajl::ParamSpec;
using ajl::ParamType;
using ajl::ParamValue;

namespace
{
const unsigned kAllNodes[] = {ajl::kGpMapper,       ajl::kAucbPlanner,    ajl::kMapPublisher, ajl::kFieldSimulator,
                              ajl::kAgentSimulator, ajl::kCrowdSimulator, ajl::kLatencyProbe, ajl::kReadingStreamer};
const unsigned kConfiguredNodes[] = {ajl::kGpMapper, ajl::kAucbPlanner, ajl::kMapPublisher, ajl::kFieldSimulator,
                                     ajl::kAgentSimulator};

XmlRpc::XmlRpcValue toXmlRpc(const ParamValue& v)
{
  switch (v.index())
  {
    case 0:
      return XmlRpc::XmlRpcValue(std::get<bool>(v));
    case 1:
      return XmlRpc::XmlRpcValue(std::get<int>(v));
    case 2:
      return XmlRpc::XmlRpcValue(std::get<double>(v));
    default:
      return XmlRpc::XmlRpcValue(std::get<std::string>(v));
  }
}

const ParamValue& defaultOf(const std::string& key, unsigned node)
{
  const ParamSpec* s = ajl::findParamSpec(key, node);
  if (s == nullptr || !s->default_value)
    throw std::runtime_error("no default for " + key);
  return *s->default_value;
}

/** A YAML scalar read as the spec's type. */
ParamValue fromYaml(const ParamSpec& spec, const YAML::Node& n)
{
  switch (spec.type)
  {
    case ParamType::kBool:
      return n.as<bool>();
    case ParamType::kInt:
      return n.as<int>();
    case ParamType::kDouble:
      return n.as<double>();
    default:
      return n.as<std::string>();
  }
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* typeName(ParamType t)
{
  switch (t)
  {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    default:
      return "string";
  }
}

/** The docs/ROS.md row of a spec. */
std::string docRow(const ParamSpec& s)
{
  return "| `" + s.key + "` | " + typeName(s.type) + (s.unit.empty() ? "" : " [" + s.unit + "]") + " | " +
         s.defaultText() + " | " + s.rangeText() + " | " + s.doc + " |";
}
}  // namespace

TEST(ParameterTable, OneSpecPerKeyAndNodeWithValidDefaults)
{
  std::set<std::pair<std::string, unsigned>> seen;
  for (const ParamSpec& s : ajl::parameterTable())
  {
    SCOPED_TRACE(s.key);
    EXPECT_NE(s.nodes, 0u);
    EXPECT_FALSE(s.doc.empty());
    for (unsigned node : kAllNodes)
    {
      if (s.nodes & node)
      {
        EXPECT_TRUE(seen.insert({s.key, node}).second) << "two specs of " << s.key << " for " << ajl::nodeName(node);
      }
    }
    EXPECT_FALSE(s.required && s.default_value.has_value());
    EXPECT_TRUE(!s.profile || s.nodes == ajl::kGpMapper);
    if (s.default_value)
    {
      EXPECT_EQ(s.default_value->index(), static_cast<std::size_t>(s.type));
      // The default passes its own checks.
      EXPECT_NO_THROW(ajl::convertParamValue(s, toXmlRpc(*s.default_value), "~" + s.key));
    }
  }
}

TEST(ParameterTable, DefaultsAreTheCoreDefaults)
{
  // gp_mapper: profile keys default to the best profile; plain keys are the same in both profiles.
  const auto best = ajl::localization::bestProfile();
  const auto paper = ajl::localization::paperProfile();
  const unsigned gp = ajl::kGpMapper;
  EXPECT_EQ(std::get<std::string>(defaultOf("mean", gp)), ajl::localization::meanKindName(best.mean));
  EXPECT_EQ(std::get<bool>(defaultOf("floor_noise", gp)), best.floor_noise);
  EXPECT_EQ(std::get<double>(defaultOf("floor_band_db", gp)), best.floor_band_db);
  EXPECT_EQ(std::get<double>(defaultOf("floor_noise_factor", gp)), best.floor_noise_factor);
  EXPECT_EQ(std::get<int>(defaultOf("restarts", gp)), best.restarts);
  EXPECT_EQ(std::get<int>(defaultOf("warm_restarts", gp)), best.warm_restarts);
  EXPECT_EQ(std::get<int>(defaultOf("refit_every", gp)), best.refit_every);
  EXPECT_EQ(std::get<double>(defaultOf("refit_growth", gp)), best.refit_growth);
  EXPECT_EQ(std::get<bool>(defaultOf("refit_cold", gp)), best.refit_cold);
  EXPECT_EQ(std::get<int>(defaultOf("max_fit_iterations", gp)), best.max_fit_iterations);
  EXPECT_EQ(std::get<int>(defaultOf("warm_max_fit_iterations", gp)), best.warm_max_fit_iterations);
  EXPECT_EQ(std::get<bool>(defaultOf("exploit", gp)), best.exploit);
  EXPECT_EQ(std::get<double>(defaultOf("exploit_radius", gp)), best.exploit_radius_m);
  EXPECT_EQ(std::get<double>(defaultOf("region_beta", gp)), best.region_beta);
  EXPECT_EQ(std::get<int>(defaultOf("local_every", gp)), best.local_every);
  EXPECT_EQ(std::get<double>(defaultOf("local_radius", gp)), best.local_radius_m);
  EXPECT_EQ(std::get<int>(defaultOf("local_patience", gp)), best.local_patience);
  EXPECT_EQ(std::get<int>(defaultOf("stop_window", gp)), best.stop_window);
  EXPECT_EQ(std::get<double>(defaultOf("stop_radius", gp)), best.stop_radius_m);
  EXPECT_EQ(std::get<double>(defaultOf("stop_region", gp)), best.stop_region_m);
  EXPECT_EQ(std::get<int>(defaultOf("max_jammers", gp)), best.max_jammers);
  EXPECT_EQ(paper.max_jammers, best.max_jammers);
  EXPECT_EQ(std::get<double>(defaultOf("search_evidence", gp)), best.search_evidence_db);
  EXPECT_EQ(paper.search_evidence_db, best.search_evidence_db);
  EXPECT_EQ(std::get<int>(defaultOf("search_evidence_patience", gp)), best.search_evidence_patience);
  EXPECT_EQ(paper.search_evidence_patience, best.search_evidence_patience);
  EXPECT_EQ(std::get<double>(defaultOf("search_scan_gain", gp)), best.search_scan_gain);
  EXPECT_EQ(paper.search_scan_gain, best.search_scan_gain);
  for (const auto& p : {best, paper})
  {
    EXPECT_EQ(std::get<std::string>(defaultOf("acquisition", gp)), p.acquisition);
    EXPECT_EQ(std::get<double>(defaultOf("kappa", gp)), p.kappa);
    EXPECT_EQ(std::get<double>(defaultOf("budget_steps", gp)), p.budget_steps);
    EXPECT_EQ(std::get<int>(defaultOf("seed", gp)), static_cast<int>(p.seed));
    EXPECT_FALSE(p.noise_variance_db2.has_value());  // absent = the scenario's, like the optional key
  }
  // aucb_planner: the strategy's defaults, and the localizer's where both read a key.
  const ajl::planning::StrategyParams sp;
  const unsigned pl = ajl::kAucbPlanner;
  EXPECT_EQ(std::get<int>(defaultOf("readings_per_iteration", pl)), sp.measurements);
  EXPECT_EQ(std::get<int>(defaultOf("readings_per_iteration", pl)), best.readings_per_iteration);
  EXPECT_EQ(std::get<double>(defaultOf("budget_steps", pl)), sp.budget_steps);
  EXPECT_EQ(std::get<double>(defaultOf("lambda_len", pl)), sp.lambda_len);
  EXPECT_EQ(std::get<double>(defaultOf("lambda_len", pl)), best.lambda_len);
  EXPECT_EQ(std::get<double>(defaultOf("lambda_info", pl)), sp.lambda_info);
  EXPECT_EQ(std::get<double>(defaultOf("lambda_info", pl)), best.lambda_info);
  EXPECT_EQ(std::get<int>(defaultOf("connectivity", pl)), sp.connectivity);
  EXPECT_EQ(std::get<std::string>(defaultOf("planner", pl)), sp.planner);
  EXPECT_EQ(std::get<double>(defaultOf("planner_time_limit", pl)), sp.planner_time_limit_s);
  EXPECT_EQ(std::get<std::string>(defaultOf("strategy", pl)), best.strategy);
  // Shared keys: one spec for both nodes.
  for (const char* key : {"budget_steps", "scenario", "frame_id", "robot_frame", "tf_timeout", "obstacle_min_height",
                          "seed"})
    EXPECT_EQ(ajl::findParamSpec(key, gp), ajl::findParamSpec(key, pl)) << key;
  // map_publisher and field_simulator.
  EXPECT_EQ(std::get<double>(defaultOf("obstacle_min_height", ajl::kMapPublisher)),
            ajl::world::WorldParams().obstacle_min_height_m);
  const ajl::field::PropagationParams prop;
  EXPECT_EQ(std::get<double>(defaultOf("builtin_path_loss_exponent", ajl::kFieldSimulator)), prop.path_loss_exponent);
  EXPECT_EQ(std::get<double>(defaultOf("builtin_wall_loss_db", ajl::kFieldSimulator)), prop.wall_loss_db);
  EXPECT_EQ(std::get<int>(defaultOf("builtin_max_walls", ajl::kFieldSimulator)), prop.max_walls);
}

TEST(ParameterTable, ConfigFilesAgreeWithTheTable)
{
  // Real keys: known to the node, value = the default. Commented "# key: value" lines: known keys; profile keys show
  // the best profile's value, optional keys a valid example. Every key of the node is in its file.
  const std::regex commented("^# ([a-z][a-z0-9_]*): (\\S+)$");
  for (unsigned node : kConfiguredNodes)
  {
    const std::string path = std::string(AJL_SOURCE_DIR) + "/config/" + ajl::nodeName(node) + ".yaml";
    SCOPED_TRACE(path);
    std::set<std::string> listed;
    const YAML::Node yaml = YAML::LoadFile(path);
    for (const auto& kv : yaml)
    {
      const std::string key = kv.first.as<std::string>();
      const ParamSpec* s = ajl::findParamSpec(key, node);
      ASSERT_NE(s, nullptr) << key << " is not a " << ajl::nodeName(node) << " parameter";
      ASSERT_TRUE(s->default_value.has_value()) << key << " has no default: it must stay commented out";
      EXPECT_FALSE(s->profile) << key << " is a profile key: set, it would override profile:=paper";
      EXPECT_EQ(fromYaml(*s, kv.second), *s->default_value) << key;
      listed.insert(key);
    }
    std::istringstream lines(readFile(path));
    std::string line;
    std::smatch m;
    while (std::getline(lines, line))
    {
      if (!std::regex_match(line, m, commented))
        continue;
      const std::string key = m[1];
      const ParamSpec* s = ajl::findParamSpec(key, node);
      ASSERT_NE(s, nullptr) << "commented key " << key << " is not a " << ajl::nodeName(node) << " parameter";
      const YAML::Node value = YAML::Load(m[2].str());
      if (s->profile)
      {
        EXPECT_EQ(fromYaml(*s, value), *s->default_value) << key;
      }
      else if (!s->required)
      {
        EXPECT_FALSE(s->default_value.has_value()) << key << " has a default: list it uncommented";
        EXPECT_NO_THROW(ajl::convertParamValue(*s, toXmlRpc(fromYaml(*s, value)), key)) << key;
      }
      listed.insert(key);
    }
    for (const ParamSpec* s : ajl::nodeParamSpecs(node))
      EXPECT_EQ(listed.count(s->key), 1u) << s->key << " is missing in " << path;
  }
}

TEST(ParameterTable, RosDocListsEveryKey)
{
  const std::string doc = readFile(std::string(AJL_SOURCE_DIR) + "/docs/ROS.md");
  ASSERT_FALSE(doc.empty());
  for (unsigned node : kAllNodes)
  {
    const std::string heading = std::string("#### ") + ajl::nodeName(node) + " parameters";
    const std::size_t at = doc.find(heading);
    ASSERT_NE(at, std::string::npos) << heading;
    const std::size_t end = doc.find("\n#", at + heading.size());
    const std::string section = doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
    for (const ParamSpec* s : ajl::nodeParamSpecs(node))
      EXPECT_NE(section.find(docRow(*s)), std::string::npos)
          << heading << " lacks (or has another text for) the row\n" << docRow(*s);
  }
}

TEST(ParameterTable, UnknownKeysAreFoundWithTheClosestKnownOne)
{
  const std::vector<std::string> names{"/aucb_planner/planner",     "/aucb_planner/budget_step",
                                       "/aucb_planner/lamda_info",  "/aucb_planner/frobnicate",
                                       "/aucb_planner/sub/planner", "/gp_mapper/planner",
                                       "/aucb_planner_2/foo",       "/rosdistro"};
  const auto unknown = ajl::unknownParamKeys(names, "/aucb_planner", ajl::kAucbPlanner);
  ASSERT_EQ(unknown.size(), 4u);
  EXPECT_EQ(unknown[0], (std::pair<std::string, std::string>{"budget_step", "budget_steps"}));
  EXPECT_EQ(unknown[1], (std::pair<std::string, std::string>{"lamda_info", "lambda_info"}));
  EXPECT_EQ(unknown[2].first, "frobnicate");
  EXPECT_EQ(unknown[2].second, "");
  EXPECT_EQ(unknown[3].first, "sub/planner");
  // gp_mapper does not plan: ~planner is unknown to it.
  const auto gp = ajl::unknownParamKeys(names, "/gp_mapper/", ajl::kGpMapper);
  ASSERT_EQ(gp.size(), 1u);
  EXPECT_EQ(gp[0].first, "planner");
}
