<?xml version="1.0"?>
<!-- Closed-loop simulation of a team of three robots on one scenario (docs/ROS.md "Teams"): the base station
     (launch/team_mapper.launch: map_publisher, one gp_mapper for all readings) and per robot its planner
     (launch/robot_planner.launch), agent_simulator (tf2 map -> robot_k/base_link) and field_simulator (its receiver,
     readings on /rss), D0 from crowd_simulator, and rviz with rviz/team.rviz (one colour per robot). -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <!-- Street cells of tiny_canyon on its east side; set all six for another scenario. -->
  <arg name="start_0_x" default="35.0"/>
  <arg name="start_0_y" default="1.0"/>
  <arg name="start_1_x" default="35.0"/>
  <arg name="start_1_y" default="-37.0"/>
  <arg name="start_2_x" default="35.0"/>
  <arg name="start_2_y" default="39.0"/>
  <arg name="coordination" default="coordinated" doc="coordinated | independent"/>
  <arg name="speed" default="4.0" doc="robot speed [m/s]"/>
  <arg name="reading_rate" default="2.0" doc="readings per second of each robot's receiver [Hz]"/>
  <arg name="min_batch" default="2"/>
  <arg name="profile" default="best"/>
  <arg name="strategy" default="aucb" doc="aucb | aucb_inf"/>
  <arg name="seed" default="1"/>
  <arg name="initial_readings" default="35"/>
  <arg name="headless" default="false"/>
  <arg name="reading_log" default="/tmp/ajl_demo_multi_readings.csv"/>
  <arg name="output" default="screen"/>

  <include file="$(find active_jammer_localization)/launch/team_mapper.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="robots" value="robot_0,robot_1,robot_2"/>
    <arg name="coordination" value="$(arg coordination)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="min_batch" value="$(arg min_batch)"/>
    <arg name="reading_log" value="$(arg reading_log)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <include file="$(find active_jammer_localization)/launch/robot_sim.launch">
    <arg name="robot" value="robot_0"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="start_x" value="$(arg start_0_x)"/>
    <arg name="start_y" value="$(arg start_0_y)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="reading_rate" value="$(arg reading_rate)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="seed" value="$(eval arg('seed') * 10 + 0)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find active_jammer_localization)/launch/robot_sim.launch">
    <arg name="robot" value="robot_1"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="start_x" value="$(arg start_1_x)"/>
    <arg name="start_y" value="$(arg start_1_y)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="reading_rate" value="$(arg reading_rate)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="seed" value="$(eval arg('seed') * 10 + 1)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find active_jammer_localization)/launch/robot_sim.launch">
    <arg name="robot" value="robot_2"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="start_x" value="$(arg start_2_x)"/>
    <arg name="start_y" value="$(arg start_2_y)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="reading_rate" value="$(arg reading_rate)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="seed" value="$(eval arg('seed') * 10 + 2)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node pkg="active_jammer_localization" type="crowd_simulator" name="crowd_simulator" output="$(arg output)"
        clear_params="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="count" value="$(arg initial_readings)"/>
    <param name="seed" value="$(arg seed)"/>
    <remap from="readings" to="rss"/>
  </node>

  <node unless="$(arg headless)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find active_jammer_localization)/rviz/team.rviz"/>
</launch>
