# agent_simulator: a point robot for closed-loop simulation. Follows `plan` (and `waypoints`) from aucb_planner at a
# constant speed and broadcasts frame_id -> robot_frame with tf2; publishes ~pose. Every private (~) key with its
# range and default (src/ros/parameter_table.cpp; test_parameter_table checks this file against it).

# Robot frame, looked up in the map frame with tf2 (gp_mapper: where the robot is for the local exploitation step;
# aucb_planner: the plan's start). Default base_link.
robot_frame: base_link
# Fixed frame the robot pose is broadcast in. Default map.
frame_id: map
# Start position in frame_id (put it on a street cell) [m]. Default 0.0.
start_x: 0.0
# Start position in frame_id [m]. Default 0.0.
start_y: 0.0
# Start heading [rad]. Default 0.0.
start_yaw: 0.0
# Driving speed [m/s]. Range: > 0.0. Default 2.0.
speed: 2.0
# tf2 broadcast and motion update rate [Hz]. Range: > 0.0. Default 20.0.
rate: 20.0
# Pause at every measurement waypoint [s]. Range: >= 0.0. Default 0.0.
dwell: 0.0
