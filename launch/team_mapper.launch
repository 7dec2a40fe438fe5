<?xml version="1.0"?>
<!-- The base station of a robot team (docs/ROS.md "Teams"): map_publisher + one gp_mapper for every robot's readings.
     gp_mapper reads each robot's pose from tf2 map -> <robot>/<robot_frame>, and after every update publishes each
     robot's acquisition map and coordinated target on /<robot>/acquisition_raw for that robot's planner
     (launch/robot_planner.launch, on the robot); it reads the target each planner plans to from /<robot>/target. -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <arg name="robots" default="robot_0,robot_1,robot_2" doc="comma-separated robot names (tf prefixes, namespaces)"/>
  <arg name="coordination" default="coordinated" doc="coordinated | independent"/>
  <arg name="readings_topic" default="rss" doc="RssReading input topic of every robot's receiver"/>
  <arg name="map_frame" default="" doc="map frame; empty = the scenario's frame_id"/>
  <arg name="robot_frame" default="base_link" doc="each robot's pose: &lt;robot&gt;/&lt;robot_frame&gt;"/>
  <arg name="profile" default="best"/>
  <arg name="min_batch" default="1"/>
  <arg name="reading_log" default="" doc="empty = ~/.ros/active_jammer_localization/gp_mapper_readings.csv"/>
  <arg name="output" default="screen"/>

  <node pkg="active_jammer_localization" type="map_publisher" name="map_publisher" output="$(arg output)"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/map_publisher.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param if="$(eval arg('map_frame') != '')" name="frame_id" value="$(arg map_frame)"/>
  </node>

  <node pkg="active_jammer_localization" type="gp_mapper" name="gp_mapper" output="$(arg output)"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/gp_mapper.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param if="$(eval arg('map_frame') != '')" name="frame_id" value="$(arg map_frame)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="coordination" value="$(arg coordination)"/>
    <param name="robot_frame" value="$(arg robot_frame)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="min_batch" value="$(arg min_batch)"/>
    <param if="$(eval arg('reading_log') != '')" name="reading_log" value="$(arg reading_log)"/>
    <remap from="readings" to="$(arg readings_topic)"/>
  </node>
</launch>
