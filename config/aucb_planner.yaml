# aucb_planner: the planner node. Subscribes `acquisition` (active_jammer_localization/FloatGrid, gp_mapper's
# ~acquisition_raw) and the robot pose (tf2 frame_id -> robot_frame); plans through OMPL's Planner::solve() with the
# A-UCB* objective and publishes ~plan, ~waypoints (nav_msgs/Path) and ~target; services ~next_waypoints and ~reset.
# Every private (~) key with its meaning, unit, range and default (src/ros/parameter_table.cpp; test_parameter_table
# checks this file against it). Commented keys: required (the launch file sets it) or optional (absent has a meaning
# of its own; YAML ~ cannot be sent to the parameter server, so leave the key out). Unknown keys are warned about.

# Scenario directory (containing scenario.yaml) or the YAML file itself; the launch files set it. Required.
# scenario: /path/to/scenario
# Map frame of every output; absent = the scenario's frame_id (usually map).
# frame_id: map
# Robot frame, looked up in the map frame with tf2 (gp_mapper: where the robot is for the local exploitation step;
# aucb_planner: the plan's start). Default base_link.
robot_frame: base_link
# How long to wait for a tf2 transform (gp_mapper: a reading's frame at its stamp; aucb_planner: the robot pose) [s].
# Range: >= 0.0. Default 0.2.
tf_timeout: 0.2
# A cell is an obstacle when its building height exceeds this; the same value for every node [m]. Range: >= 0.0.
# Default 0.5.
obstacle_min_height: 0.5
# Seed of the node's random choices (gp_mapper: GP restarts and Thompson sampling; aucb_planner: rm/ris; simulators:
# noise and cells); same seed and inputs, same outputs. Range: >= 0. Default 1.
seed: 1
# delta: a plan is cut after this many grid steps (aucb_planner: the path; gp_mapper: the reach of the local
# exploitation step); .inf = no cut [steps]. Range: >= 1.0 or .inf. Default 50.0.
budget_steps: 50.0
# aucb (A-UCB*, paper), aucb_inf (no budget cut), rm (random 4-neighbour walk), ris (random i.i.d. cells, no path).
# Range: one of: aucb, aucb_inf, rm, ris. Default aucb.
strategy: aucb
# OMPL planner of aucb/aucb_inf, on the A-UCB* objective: AUCBStar (exact A* on the grid, paper) or a sampling planner
# for comparison. Range: one of: AUCBStar, RRTstar, PRMstar, LazyPRMstar, BITstar, ABITstar, InformedRRTstar,
# SORRTstar, RRTXstatic, RRTsharp, LBTRRT, FMT, BFMT, SST, RRT, RRTConnect, PRM, LazyPRM, EST, BiEST. Default
# AUCBStar.
planner: AUCBStar
# Time a sampling planner gets per plan (AUCBStar: no limit) [s]. Range: > 0.0. Default 1.0.
planner_time_limit: 1.0
# arrival: plan when a new map is in and the robot reached the end of the last plan; every_map: on every new map.
# Range: one of: arrival, every_map. Default arrival.
replan: arrival
# b_n: measurement waypoints per plan. Range: >= 1. Default 2.
readings_per_iteration: 2
# A-UCB* edge cost (lambda_len - lambda_info * a~) * |x - x'|: travel weight, > lambda_info [1/m]. Range: > 0.0.
# Default 1.0.
lambda_len: 1.0
# A-UCB* information weight [1/m]. Range: >= 0.0. Default 0.5.
lambda_info: 0.5
# AUCBStar's grid moves: 8 (no corner cutting) or 4. Range: one of: 4, 8. Default 8.
connectivity: 8
# Arrival distance to the end of the plan; absent = 0.75 grid cells [m]. Range: > 0.0.
# goal_tolerance: 1.5
# Replan with the newest map anyway when the robot has not arrived after this long [s]. Range: > 0.0. Default 60.0.
replan_timeout: 60.0
# How often the arrival is checked [Hz]. Range: > 0.0. Default 10.0.
check_rate: 10.0
