<?xml version="1.0"?>
<!-- One robot of a team (docs/ROS.md "Teams"), run on the robot: its aucb_planner in namespace /<robot>. It plans from
     tf2 map -> <robot>/<robot_frame> to the target gp_mapper chose for it (/<robot>/acquisition_raw) and publishes
     /<robot>/plan, /<robot>/waypoints, /<robot>/target and the service /<robot>/aucb_planner/next_waypoints. -->
<launch>
  <arg name="robot" doc="robot name: namespace and tf prefix"/>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"/>
  <arg name="map_frame" default="" doc="map frame; empty = the scenario's frame_id"/>
  <arg name="robot_frame" default="base_link"/>
  <arg name="strategy" default="aucb" doc="aucb | aucb_inf (the team maps are acquisition maps)"/>
  <arg name="planner" default="AUCBStar"/>
  <arg name="replan" default="arrival" doc="arrival: finish a plan, then plan to the newest target; every_map: replan on every map"/>
  <arg name="seed" default="1"/>
  <arg name="output" default="screen"/>

  <group ns="$(arg robot)">
    <node pkg="active_jammer_localization" type="aucb_planner" name="aucb_planner" output="$(arg output)"
          clear_params="true" required="true">
      <rosparam command="load" file="$(find active_jammer_localization)/config/aucb_planner.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param if="$(eval arg('map_frame') != '')" name="frame_id" value="$(arg map_frame)"/>
      <param name="robot_frame" value="$(arg robot)/$(arg robot_frame)"/>
      <param name="strategy" value="$(arg strategy)"/>
      <param name="planner" value="$(arg planner)"/>
      <param name="replan" value="$(arg replan)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="acquisition" to="acquisition_raw"/>
      <remap from="~plan" to="plan"/>
      <remap from="~waypoints" to="waypoints"/>
      <remap from="~target" to="target"/>
    </node>
  </group>
</launch>
