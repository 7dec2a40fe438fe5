<?xml version="1.0"?>
<!-- Soak (docs/ROS.md "Soak"): reading_streamer streams `rate` readings/s for `duration` s of the scenario's field
     along a random walk over F into the localizer (gp_mapper + aucb_planner, or the single-process jammer_localizer),
     with the robot pose on tf2 (plus `tf_jitter` m of noise), then prints sent / received / logged / in model, the
     update times (p50 / p95 / max) and the mapper's memory after every minute, and ends the launch. -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/munich_core"/>
  <arg name="rate" default="50.0" doc="readings per second"/>
  <arg name="duration" default="600.0" doc="streaming time [s]"/>
  <arg name="tf_jitter" default="0.05" doc="noise on the broadcast pose [m]"/>
  <arg name="speed" default="2.0" doc="robot speed along the walk [m/s]"/>
  <arg name="seed" default="1"/>
  <arg name="quiet_timeout" default="120.0" doc="after streaming, wait at most this long for the mapper to catch up [s]"/>
  <arg name="single_process" default="false"/>
  <arg name="reading_log" default="/tmp/ajl_soak_readings.csv"/>
  <arg name="prefix" value="$(eval '/jammer_localizer' if single_process else '')"/>

  <include file="$(find active_jammer_localization)/launch/localizer.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="reading_log" value="$(arg reading_log)"/>
    <arg name="single_process" value="$(arg single_process)"/>
    <arg name="output" value="log"/>
  </include>

  <node pkg="active_jammer_localization" type="reading_streamer" name="reading_streamer" output="screen"
        required="true" clear_params="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="tf_jitter" value="$(arg tf_jitter)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="quiet_timeout" value="$(arg quiet_timeout)"/>
    <param name="status_topic" value="$(arg prefix)/gp_mapper/status"/>
    <remap from="readings" to="rss"/>
  </node>
</launch>
