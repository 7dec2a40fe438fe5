<?xml version="1.0"?>
<!-- Noisy jammer RSS readings on `rss` at the robot pose (tf2 map -> base_link) from a scenario's field. -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"
       doc="scenario directory or scenario.yaml"/>
  <arg name="rate" default="1.0" doc="readings per second [Hz]"/>
  <arg name="seed" default="1" doc="noise seed"/>

  <node pkg="active_jammer_localization" type="field_simulator" name="field_simulator" output="screen"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/field_simulator.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
