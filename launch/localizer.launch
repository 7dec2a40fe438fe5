<?xml version="1.0"?>
<!-- The localisation nodes alone, for a real robot: gp_mapper (GP, maps, estimates) and aucb_planner (A-UCB*).
     Feed RssReading messages on `readings_topic`, provide tf2 map_frame -> robot_frame, consume
     /aucb_planner/waypoints (or /aucb_planner/plan, or the service /aucb_planner/next_waypoints).
     single_process:=true runs both in one executable (jammer_localizer) without serialising the grids; its topics
     are then /jammer_localizer/gp_mapper/* and /jammer_localizer/aucb_planner/*. -->
<launch>
  <arg name="scenario" default="$(find active_jammer_localization)/maps/tiny_canyon"
       doc="scenario directory or scenario.yaml (grid, buildings)"/>
  <arg name="readings_topic" default="rss" doc="RssReading input topic"/>
  <arg name="map_frame" default="" doc="map frame; empty = the scenario's frame_id"/>
  <arg name="robot_frame" default="base_link" doc="robot frame for the planner's start pose"/>
  <arg name="profile" default="best" doc="localizer profile: best | paper"/>
  <arg name="strategy" default="aucb" doc="sampling strategy: aucb | aucb_inf | rm | ris"/>
  <arg name="planner" default="AUCBStar"
       doc="OMPL planner of aucb/aucb_inf on the A-UCB* objective: AUCBStar (paper), RRTstar, PRMstar, LazyPRMstar, BITstar, ..."/>
  <arg name="planner_time_limit" default="1.0" doc="time a sampling planner gets per plan [s]"/>
  <arg name="replan" default="arrival" doc="arrival | every_map"/>
  <arg name="min_batch" default="1" doc="readings per model update"/>
  <arg name="reading_log" default="" doc="append-only reading log; empty = ~/.ros/active_jammer_localization/&lt;node&gt;_readings.csv"/>
  <arg name="resume_from" default="" doc="reading log or save file to resume from; empty = start empty"/>
  <arg name="single_process" default="false" doc="both nodes in one process (slow robot computers)"/>
  <arg name="respawn" default="false"
       doc="restart a crashed node, the localizer resuming from its reading log (no accepted reading is lost); false = the nodes are required (one dies, the launch ends)"/>
  <arg name="output" default="screen"/>
  <!-- Empty arguments leave the optional keys out (absent = their documented default), never set them to "". -->
  <arg name="has_map_frame" value="$(eval arg('map_frame') != '')"/>
  <arg name="has_reading_log" value="$(eval arg('reading_log') != '' and not respawn)"/>
  <arg name="has_resume_from" value="$(eval arg('resume_from') != '' and not respawn)"/>
  <!-- respawn: reading_log and resume_from are the same file, so every (re)start continues where the last one died;
       the first start finds no file and starts empty. Absent reading_log: the node's default path. -->
  <arg name="log_path" value="$(eval arg('reading_log') if arg('reading_log') != '' else optenv('ROS_HOME', optenv('HOME', '') + '/.ros') + '/active_jammer_localization/' + ('jammer_localizer' if single_process else 'gp_mapper') + '_readings.csv')"/>
  <arg name="required" value="$(eval not respawn)"/>

  <group unless="$(arg single_process)">
    <node pkg="active_jammer_localization" type="gp_mapper" name="gp_mapper" output="$(arg output)"
          clear_params="true" required="$(arg required)" respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(find active_jammer_localization)/config/gp_mapper.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param if="$(arg has_map_frame)" name="frame_id" value="$(arg map_frame)"/>
      <param name="profile" value="$(arg profile)"/>
      <param name="min_batch" value="$(arg min_batch)"/>
      <param if="$(arg has_reading_log)" name="reading_log" value="$(arg reading_log)"/>
      <param if="$(arg has_resume_from)" name="resume_from" value="$(arg resume_from)"/>
      <param if="$(arg respawn)" name="reading_log" value="$(arg log_path)"/>
      <param if="$(arg respawn)" name="resume_from" value="$(arg log_path)"/>
      <remap from="readings" to="$(arg readings_topic)"/>
    </node>

    <node pkg="active_jammer_localization" type="aucb_planner" name="aucb_planner" output="$(arg output)"
          clear_params="true" required="$(arg required)" respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(find active_jammer_localization)/config/aucb_planner.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param if="$(arg has_map_frame)" name="frame_id" value="$(arg map_frame)"/>
      <param name="robot_frame" value="$(arg robot_frame)"/>
      <param name="strategy" value="$(arg strategy)"/>
      <param name="planner" value="$(arg planner)"/>
      <param name="planner_time_limit" value="$(arg planner_time_limit)"/>
      <param name="replan" value="$(arg replan)"/>
      <remap from="acquisition" to="gp_mapper/acquisition_raw"/>
    </node>
  </group>

  <node if="$(arg single_process)" pkg="active_jammer_localization" type="jammer_localizer" name="jammer_localizer"
        output="$(arg output)" clear_params="true" required="$(arg required)" respawn="$(arg respawn)"
        respawn_delay="1">
    <rosparam command="load" ns="gp_mapper" file="$(find active_jammer_localization)/config/gp_mapper.yaml"/>
    <rosparam command="load" ns="aucb_planner" file="$(find active_jammer_localization)/config/aucb_planner.yaml"/>
    <param name="gp_mapper/scenario" value="$(arg scenario)"/>
    <param if="$(arg has_map_frame)" name="gp_mapper/frame_id" value="$(arg map_frame)"/>
    <param name="gp_mapper/profile" value="$(arg profile)"/>
    <param name="gp_mapper/min_batch" value="$(arg min_batch)"/>
    <param if="$(arg has_reading_log)" name="gp_mapper/reading_log" value="$(arg reading_log)"/>
    <param if="$(arg has_resume_from)" name="gp_mapper/resume_from" value="$(arg resume_from)"/>
    <param if="$(arg respawn)" name="gp_mapper/reading_log" value="$(arg log_path)"/>
    <param if="$(arg respawn)" name="gp_mapper/resume_from" value="$(arg log_path)"/>
    <param name="aucb_planner/scenario" value="$(arg scenario)"/>
    <param if="$(arg has_map_frame)" name="aucb_planner/frame_id" value="$(arg map_frame)"/>
    <param name="aucb_planner/robot_frame" value="$(arg robot_frame)"/>
    <param name="aucb_planner/strategy" value="$(arg strategy)"/>
    <param name="aucb_planner/planner" value="$(arg planner)"/>
    <param name="aucb_planner/planner_time_limit" value="$(arg planner_time_limit)"/>
    <param name="aucb_planner/replan" value="$(arg replan)"/>
    <remap from="readings" to="$(arg readings_topic)"/>
  </node>
</launch>
