<?xml version="1.0"?>
<!-- One simulated robot of a team (demo_multi.launch): its planner (robot_planner.launch), agent_simulator driving
     /<robot>/plan with tf2 map -> <robot>/base_link, and field_simulator, its receiver, publishing on /rss. -->
<launch>
  <arg name="robot"/>
  <arg name="scenario"/>
  <arg name="start_x"/>
  <arg name="start_y"/>
  <arg name="speed" default="4.0"/>
  <arg name="reading_rate" default="2.0"/>
  <arg name="strategy" default="aucb"/>
  <arg name="seed" default="1"/>
  <arg name="output" default="screen"/>

  <include file="$(find active_jammer_localization)/launch/robot_planner.launch">
    <arg name="robot" value="$(arg robot)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <group ns="$(arg robot)">
    <node pkg="active_jammer_localization" type="agent_simulator" name="agent_simulator" output="$(arg output)"
          clear_params="true" required="true">
      <rosparam command="load" file="$(find active_jammer_localization)/config/agent_simulator.yaml"/>
      <param name="robot_frame" value="$(arg robot)/base_link"/>
      <param name="start_x" value="$(arg start_x)"/>
      <param name="start_y" value="$(arg start_y)"/>
      <param name="speed" value="$(arg speed)"/>
    </node>
    <node pkg="active_jammer_localization" type="field_simulator" name="field_simulator" output="$(arg output)"
          clear_params="true" required="true">
      <rosparam command="load" file="$(find active_jammer_localization)/config/field_simulator.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="base_frame" value="$(arg robot)/base_link"/>
      <param name="rate" value="$(arg reading_rate)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="rss" to="/rss"/>
    </node>
  </group>
</launch>
