<?xml version="1.0"?>
<!-- The whole localizer for a robot: map_publisher (obstacle grid `map`, building markers) + gp_mapper +
     aucb_planner (launch/localizer.launch), optionally as one process (single_process:=true). -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <arg name="readings_topic" default="rss"/>
  <arg name="map_frame" default="" doc="map frame; empty = the scenario's frame_id"/>
  <arg name="robot_frame" default="base_link"/>
  <arg name="profile" default="best"/>
  <arg name="strategy" default="aucb"/>
  <arg name="planner" default="AUCBStar" doc="OMPL planner: AUCBStar (paper), RRTstar, PRMstar, LazyPRMstar, BITstar, ..."/>
  <arg name="planner_time_limit" default="1.0" doc="time a sampling planner gets per plan [s]"/>
  <arg name="replan" default="arrival"/>
  <arg name="min_batch" default="1"/>
  <arg name="reading_log" default=""/>
  <arg name="resume_from" default=""/>
  <arg name="single_process" default="false"/>
  <arg name="respawn" default="false" doc="restart a crashed localizer node from its reading log (localizer.launch)"/>

  <node pkg="active_jammer_localization" type="map_publisher" name="map_publisher" output="screen"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/map_publisher.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param if="$(eval arg('map_frame') != '')" name="frame_id" value="$(arg map_frame)"/>
  </node>

  <include file="$(find active_jammer_localization)/launch/localizer.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="readings_topic" value="$(arg readings_topic)"/>
    <arg name="map_frame" value="$(arg map_frame)"/>
    <arg name="robot_frame" value="$(arg robot_frame)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="planner_time_limit" value="$(arg planner_time_limit)"/>
    <arg name="replan" value="$(arg replan)"/>
    <arg name="min_batch" value="$(arg min_batch)"/>
    <arg name="reading_log" value="$(arg reading_log)"/>
    <arg name="resume_from" value="$(arg resume_from)"/>
    <arg name="single_process" value="$(arg single_process)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
</launch>
