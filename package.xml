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

  <!-- ROS packages: from the ROS distribution (Noetic: ros-noetic-*); Debian 12 packages them itself
       (scripts/debian-packages.txt), rosdep has no rules for them there. -->
  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>ompl</depend>
  <!-- MRPT 2 (maps, img, ros1bridge): no one key has it everywhere. ROS distributions: the mrpt_ros packages;
       Debian's rosdep (ROS_DISTRO debian or Debian): key mrpt = libmrpt-dev 2.5 (on Ubuntu 20.04 that key is MRPT 1.5). -->
  <depend condition="$ROS_DISTRO != debian and $ROS_DISTRO != Debian">mrpt_libmaps</depend>
  <depend condition="$ROS_DISTRO != debian and $ROS_DISTRO != Debian">mrpt_libros_bridge</depend>
  <depend condition="$ROS_DISTRO == debian or $ROS_DISTRO == Debian">mrpt</depend>

  <!-- System libraries: rosdep keys of rosdep/base.yaml that resolve on Ubuntu 20.04 and Debian 12
       (README, "On a ROS Noetic robot"). LBFGSpp has no key: optional, NLopt is the fallback. -->
  <depend>eigen</depend>
  <depend>liboctomap-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>assimp</depend>
  <depend>libnlopt-dev</depend>
  <depend>osmium</depend>
  <depend>libexpat1-dev</depend>
  <depend>zlib</depend>
  <depend>bzip2</depend>
  <build_depend>libboost-program-options-dev</build_depend>
  <exec_depend>libboost-program-options</exec_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>
  <!-- scripts/*.py (plots, scenario tools) -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
