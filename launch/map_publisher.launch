<?xml version="1.0"?>
<!-- Publish a scenario's obstacle grid (`map`) and building model (`map_publisher/buildings`); optional rviz. -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/test/data/world/small"
       doc="scenario directory or scenario.yaml"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/active_jammer_localization.rviz"/>

  <node pkg="active_jammer_localization" type="map_publisher" name="map_publisher" output="screen"
        clear_params="true" required="true">
    <rosparam command="load" file="$(find active_jammer_localization)/config/map_publisher.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find active_jammer_localization)/rviz/active_jammer_localization.rviz"/>
</launch>
