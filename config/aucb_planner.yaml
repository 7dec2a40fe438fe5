# aucb_planner: the planner node. Subscribes `acquisition` (active_jammer_localization/FloatGrid, gp_mapper's
# ~acquisition_raw) and the robot pose (tf2 frame_id -> robot_frame); publishes ~plan, ~waypoints (nav_msgs/Path)
# and ~target; services ~next_waypoints and ~reset. All keys are private (~); defaults in comments.

# Scenario directory or scenario.yaml (for the feasible set). Required; the launch file sets it.
# scenario: /path/to/scenario

# Map frame. Default "": the scenario's frame_id (usually "map").
frame_id: ""
# Robot frame looked up in frame_id. Default base_link.
robot_frame: base_link
# Sampling strategy: aucb (A-UCB*, paper), aucb_inf (A-UCB* without budget), rm (random 4-neighbour walk),
# ris (random i.i.d. cells, no path). Default aucb.
strategy: aucb
# b_n: measurement waypoints per plan. Default 2 (paper).
readings_per_iteration: 2
# delta: the path is cut after this many grid steps; < 0 = no cut. Default 50 (paper).
budget_steps: 50.0
# A-UCB* edge cost (lambda_len - lambda_info * a~) * |x - x'|, a~ the acquisition normalised to [0,1] over F;
# lambda_len > lambda_info keeps every cost positive [1/m]. Defaults 1.0 and 0.5.
lambda_len: 1.0
lambda_info: 0.5
# Grid moves: 8 (no corner cutting) or 4. Default 8.
connectivity: 8
# Seed of rm/ris. Default 1.
seed: 1
# arrival: plan when a new map is in and the robot reached the end of the last plan (within goal_tolerance);
# every_map: plan on every new map (receding horizon, lowest latency). Default arrival.
replan: arrival
# Arrival distance [m]. Default 0 = 0.75 grid cells.
goal_tolerance: 0.0
# Replan with the newest map anyway when the robot has not arrived after this long [s]. Default 60.
replan_timeout: 60.0
# How often the arrival is checked [Hz]. Default 10.
check_rate: 10.0
# How long to wait for the robot pose [s]. Default 0.1.
tf_timeout: 0.1
# A cell is an obstacle when its building height exceeds this [m]. Default 0.5 (must match gp_mapper).
obstacle_min_height: 0.5
