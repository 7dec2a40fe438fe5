<?xml version="1.0"?>
<!-- Latency from a reading to new waypoints (docs/ROS.md "Latency"): latency_probe publishes `count` readings one at
     a time, each after the previous one produced waypoints; gp_mapper updates on every reading (min_batch 1),
     aucb_planner replans on every map (replan every_map); the robot stands still at (start_x, start_y). -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <arg name="start_x" default="35.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="single_process" default="false"/>
  <arg name="count" default="60"/>
  <arg name="warmup" default="35"/>
  <arg name="prefix" value="$(eval '/jammer_localizer' if single_process else '')"/>

  <include file="$(find active_jammer_localization)/launch/localizer.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="replan" value="every_map"/>
    <arg name="min_batch" value="1"/>
    <arg name="reading_log" value="/tmp/ajl_latency_readings.csv"/>
    <arg name="single_process" value="$(arg single_process)"/>
    <arg name="output" value="log"/>
  </include>

  <!-- A robot that stands still: it broadcasts map -> base_link and listens to no plan. -->
  <node pkg="active_jammer_localization" type="agent_simulator" name="agent_simulator" clear_params="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/agent_simulator.yaml"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <remap from="plan" to="no_plan"/>
    <remap from="waypoints" to="no_waypoints"/>
  </node>

  <node pkg="active_jammer_localization" type="latency_probe" name="latency_probe" output="screen" required="true"
        clear_params="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="count" value="$(arg count)"/>
    <param name="warmup" value="$(arg warmup)"/>
    <param name="waypoints_topic" value="$(arg prefix)/aucb_planner/waypoints"/>
    <param name="status_topic" value="$(arg prefix)/gp_mapper/status"/>
    <remap from="readings" to="rss"/>
  </node>
</launch>
