# agent_simulator: a point robot for closed-loop simulation. Follows `plan` (and `waypoints`) from aucb_planner at a
# constant speed and broadcasts frame_id -> robot_frame with tf2; publishes ~pose. All keys private; defaults in
# comments.

# Frames. Defaults map and base_link.
frame_id: map
robot_frame: base_link
# Start position in frame_id [m] (put it on a street cell). Defaults 0, 0; the launch files set it.
start_x: 0.0
start_y: 0.0
# Start heading [rad]. Default 0.
start_yaw: 0.0
# Driving speed [m/s]. Default 2.0.
speed: 2.0
# tf2 broadcast and motion update rate [Hz]. Default 20.
rate: 20.0
# Pause at every measurement waypoint [s] so that a reading is taken there. Default 0.
dwell: 0.0
