<?xml version="1.0"?>
<!-- Closed-loop simulation of a bundled scenario: agent_simulator (drives the plan, tf2 map -> base_link),
     field_simulator (noisy readings of the scenario's field at the robot), map_publisher, gp_mapper, aucb_planner,
     and rviz with rviz/active_jammer_localization.rviz (headless:=true: no rviz). -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <!-- Street cell of tiny_canyon, 80 m east of the jammer. Set both for another scenario. -->
  <arg name="start_x" default="35.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="speed" default="4.0" doc="robot speed [m/s]"/>
  <arg name="reading_rate" default="2.0" doc="field_simulator readings per second [Hz]"/>
  <arg name="min_batch" default="2" doc="readings per model update"/>
  <arg name="profile" default="best"/>
  <arg name="strategy" default="aucb"/>
  <arg name="planner" default="AUCBStar" doc="OMPL planner: AUCBStar (paper), RRTstar, PRMstar, LazyPRMstar, BITstar, ..."/>
  <arg name="seed" default="1"/>
  <arg name="initial_readings" default="35" doc="D0: crowdsourced readings at start (0 = none)"/>
  <arg name="headless" default="false" doc="true: no rviz"/>
  <arg name="single_process" default="false"/>
  <arg name="reading_log" default="/tmp/ajl_demo_readings.csv"/>
  <arg name="planner_ns" value="$(eval '/jammer_localizer/aucb_planner' if single_process else '/aucb_planner')"/>

  <include file="$(find active_jammer_localization)/launch/jammer_localizer.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="min_batch" value="$(arg min_batch)"/>
    <arg name="reading_log" value="$(arg reading_log)"/>
    <arg name="single_process" value="$(arg single_process)"/>
  </include>

  <node pkg="active_jammer_localization" type="agent_simulator" name="agent_simulator" output="screen"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/agent_simulator.yaml"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="speed" value="$(arg speed)"/>
    <remap from="plan" to="$(arg planner_ns)/plan"/>
    <remap from="waypoints" to="$(arg planner_ns)/waypoints"/>
  </node>

  <include file="$(find active_jammer_localization)/launch/field_simulator.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="rate" value="$(arg reading_rate)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <!-- D0: the paper's 35 crowdsourced readings at random street cells, published once at start. -->
  <node pkg="active_jammer_localization" type="crowd_simulator" name="crowd_simulator" output="screen"
        clear_params="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="count" value="$(arg initial_readings)"/>
    <param name="seed" value="$(arg seed)"/>
    <remap from="readings" to="rss"/>
  </node>

  <node unless="$(arg headless)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find active_jammer_localization)/rviz/active_jammer_localization.rviz"/>
</launch>
