// SPDX-License-Identifier: BSD-3-Clause
// convertParamValue: how a value from the parameter server is checked (no ROS master needed).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "active_jammer_localization/ros/param_reader.h"
#include "active_jammer_localization/ros/parameter_table.h"

namespace ajl = active_jammer_localization;
using XmlRpc::XmlRpcValue;

namespace
{
const ajl::ParamSpec& spec(const std::string& key, unsigned node)
{
  const ajl::ParamSpec* s = ajl::findParamSpec(key, node);
  if (s == nullptr)
    throw std::runtime_error("no spec " + key);
  return *s;
}

std::string errorOf(const ajl::ParamSpec& s, const XmlRpcValue& v)
{
  try
  {
    ajl::convertParamValue(s, v, "/node/" + s.key);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParamReader, InfinityIsExplicit)
{
  const ajl::ParamSpec& budget = spec("budget_steps", ajl::kAucbPlanner);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(std::get<double>(ajl::convertParamValue(budget, XmlRpcValue(inf), "b")), inf);  // YAML .inf
  for (const char* text : {"inf", ".inf", "Inf", "infinity"})
    EXPECT_EQ(std::get<double>(ajl::convertParamValue(budget, XmlRpcValue(text), "b")), inf) << text;
  EXPECT_EQ(std::get<double>(ajl::convertParamValue(budget, XmlRpcValue(50), "b")), 50.0);  // an int for a double
  // The old sentinel (negative = unlimited) is an error that says what to write instead.
  const std::string e = errorOf(budget, XmlRpcValue(-1.0));
  EXPECT_NE(e.find("/node/budget_steps"), std::string::npos) << e;
  EXPECT_NE(e.find(".inf"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 1"), std::string::npos) << e;
  EXPECT_FALSE(errorOf(budget, XmlRpcValue(0.5)).empty());
  EXPECT_FALSE(errorOf(budget, XmlRpcValue(std::nan(""))).empty());
  EXPECT_FALSE(errorOf(budget, XmlRpcValue(-inf)).empty());
  // Where infinity means nothing it is rejected.
  EXPECT_FALSE(errorOf(spec("lambda_len", ajl::kAucbPlanner), XmlRpcValue(inf)).empty());
  EXPECT_FALSE(errorOf(spec("lambda_len", ajl::kAucbPlanner), XmlRpcValue("inf")).empty());
}

TEST(ParamReader, TypesRangesAndChoicesAreChecked)
{
  const ajl::ParamSpec& conn = spec("connectivity", ajl::kAucbPlanner);
  EXPECT_EQ(std::get<int>(ajl::convertParamValue(conn, XmlRpcValue(4), "c")), 4);
  EXPECT_FALSE(errorOf(conn, XmlRpcValue(6)).empty());
  EXPECT_FALSE(errorOf(conn, XmlRpcValue(8.0)).empty());  // a double for an int
  const ajl::ParamSpec& rate = spec("check_rate", ajl::kAucbPlanner);
  EXPECT_FALSE(errorOf(rate, XmlRpcValue(0.0)).empty());  // > 0
  EXPECT_NO_THROW(ajl::convertParamValue(rate, XmlRpcValue(0.5), "r"));
  const ajl::ParamSpec& log = spec("log_readings", ajl::kGpMapper);
  EXPECT_FALSE(errorOf(log, XmlRpcValue(1)).empty());
  EXPECT_FALSE(errorOf(log, XmlRpcValue("true")).empty());
  EXPECT_TRUE(std::get<bool>(ajl::convertParamValue(log, XmlRpcValue(true), "l")));
  const ajl::ParamSpec& alpha = spec("marker_alpha", ajl::kMapPublisher);
  EXPECT_FALSE(errorOf(alpha, XmlRpcValue(1.5)).empty());  // [0, 1]
  // Strings: never empty (an optional key is left out instead).
  const std::string empty = errorOf(spec("frame_id", ajl::kGpMapper), XmlRpcValue(""));
  EXPECT_NE(empty.find("empty"), std::string::npos) << empty;
  // A planner name outside the factory: the message lists the known names.
  const std::string bad = errorOf(spec("planner", ajl::kAucbPlanner), XmlRpcValue("RRT*"));
  EXPECT_NE(bad.find("/node/planner"), std::string::npos) << bad;
  EXPECT_NE(bad.find("RRTstar"), std::string::npos) << bad;
  EXPECT_NE(bad.find("BITstar"), std::string::npos) << bad;
  EXPECT_EQ(std::get<std::string>(ajl::convertParamValue(spec("planner", ajl::kAucbPlanner), XmlRpcValue("PRMstar"),
                                                         "p")),
            "PRMstar");
  // A model noise variance is > 0; a simulated one may be 0 (noise-free simulation).
  EXPECT_FALSE(errorOf(spec("noise_variance", ajl::kGpMapper), XmlRpcValue(0.0)).empty());
  EXPECT_TRUE(errorOf(spec("noise_variance", ajl::kFieldSimulator), XmlRpcValue(0.0)).empty());
}

TEST(ParamReader, ARobotListIsAYamlListOrACommaSeparatedString)
{
  const ajl::ParamSpec& robots = spec("robots", ajl::kGpMapper);
  XmlRpcValue list;
  list[0] = "robot_0";
  list[1] = "robot_1";
  EXPECT_EQ(std::get<std::string>(ajl::convertParamValue(robots, list, "r")), "robot_0,robot_1");
  EXPECT_EQ(std::get<std::string>(ajl::convertParamValue(robots, XmlRpcValue("a,b"), "r")), "a,b");
  XmlRpcValue bad;
  bad[0] = "robot_0";
  bad[1] = 3;
  EXPECT_NE(errorOf(robots, bad).find("a list of names"), std::string::npos) << errorOf(robots, bad);
  XmlRpcValue comma;
  comma[0] = "a,b";
  EXPECT_NE(errorOf(robots, comma).find("without commas"), std::string::npos);
  XmlRpcValue empty;
  empty.setSize(0);
  EXPECT_NE(errorOf(robots, empty).find("empty list"), std::string::npos) << errorOf(robots, empty);
  // Other string keys stay scalars.
  EXPECT_FALSE(errorOf(spec("planner", ajl::kAucbPlanner), list).empty());
}
