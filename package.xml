<?xml version="1.0"?>
<package format="3">
  <name>active_jammer_localization</name>
  <version>0.1.0</version>
  <description>
    Active GNSS jammer localisation with a ground robot: Bayesian optimisation with a
    Gaussian-process surrogate of the received jammer power, a UCB acquisition map and
    A-UCB*, an A* planner whose edge costs reward high acquisition (OMPL planner).
  </description>
  <maintainer email="maintainers@active-jammer-localization.org">Active Jammer Localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>octomap</depend>
  <depend>ompl</depend>
  <depend>mrpt2</depend>
  <depend>yaml-cpp</depend>
  <depend>assimp</depend>
  <depend>boost</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
