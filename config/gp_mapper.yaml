# gp_mapper: the GP node. Subscribes `readings` (active_jammer_localization/RssReading), keeps the GP surrogate of the
# received jammer power (localization::JammerLocalizer) and publishes ~mean, ~stddev, ~acquisition (OccupancyGrid
# 0..100, dBm scale on ~<layer>_scale), ~acquisition_raw (FloatGrid, full precision), ~estimate (SME),
# ~estimate_boe, ~estimate_theta, ~estimates, ~markers and ~status.
# Every private (~) key with its meaning, unit, range and default (src/ros/parameter_table.cpp; test_parameter_table
# checks this file against it). Commented keys: required (the launch file sets it), optional (absent has a meaning of
# its own; YAML ~ cannot be sent to the parameter server, so leave the key out), or a profile key (the value of
# `profile` unless set; uncomment to override). Unknown keys are warned about at start-up.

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
# Update the model (and publish) after this many new accepted readings. Range: >= 1. Default 1.
min_batch: 1
# Readings needed before the first update. Range: >= 1. Default 3.
min_readings: 3
# A partial batch is ingested after waiting this long [s]. Range: > 0.0. Default 2.0.
max_wait: 2.0
# queued: an update ingests every reading queued since the last one (at least min_batch), so the node never falls
# behind; fixed: exactly min_batch readings per update (the same readings give the same updates whatever their timing,
# but the queue grows when readings come faster than updates). Range: one of: queued, fixed. Default queued.
batching: queued
# Subscriber queue of readings: holds the readings that arrive while the callback thread is busy (a service call, a tf2
# wait) [messages]. Range: >= 1. Default 10000.
reading_queue_size: 10000
# Readings stamped longer ago than this are refused (counted in rejected_stamp): a bag played without --clock and
# use_sim_time, a receiver with a wrong clock; .inf = no check [s]. Range: >= 0.0 or .inf. Default 300.0.
max_reading_age: 300.0
# Readings stamped further than this ahead of now are refused (rejected_stamp): clock skew between machines beyond
# this; .inf = no check [s]. Range: >= 0.0 or .inf. Default 5.0.
max_reading_future: 5.0
# A reading bit-identical (stamp, map position, value, variance) to one of the last this many accepted ones is refused
# (rejected_duplicate): a bag played twice; 0 = no check [readings]. Range: >= 0. Default 100000.
duplicate_window: 100000
# ~status and /diagnostics report p95 and max update time over this many updates [updates]. Range: >= 1. Default 100.
timing_window: 100
# /diagnostics WARN when more accepted readings than this wait in the node's queue for an update [readings]. Range: >=
# 1. Default 250.
diag_queue_warn: 250
# /diagnostics WARN when the last update took longer than this [s]. Range: > 0.0. Default 1.0.
diag_update_warn: 1.0
# /diagnostics ERROR after this many consecutive hyperparameter refits failed (an update that throws is an ERROR at
# once). Range: >= 1. Default 3.
diag_fit_failures_error: 3
# Append every accepted reading (and update/reset marks) to the reading log. Default true.
log_readings: true
# Reading log path; absent = $ROS_HOME/active_jammer_localization/<node>_readings.csv (ROS_HOME = ~/.ros).
# reading_log: /data/site1_readings.csv
# Replay this reading log or ~save file at start (its events after the last reset); absent = start empty. With the
# reading log's own path the node continues where it stopped.
# resume_from: /data/site1.save
# Default file of ~save and ~load; absent = <reading_log>.save.
# save_path: /data/site1.save
# Height of the display grids (above the obstacle map in rviz) [m]. Default 0.05.
display_z: 0.05
# Sphere diameter of a reading marker [m]. Range: > 0.0. Default 1.2.
marker_reading_size: 1.2
# Sphere diameter of an estimate marker [m]. Range: > 0.0. Default 3.0.
marker_estimate_size: 3.0
# Localizer profile: best (ours) or paper (the paper's loop); the profile keys below default to it. Range: one of:
# best, paper. Default best.
profile: best
# Measurement noise variance sigma^2 of the model; absent = the scenario's measurement.noise_variance [dB^2]. Range: >
# 0.0.
# noise_variance: 2.5
# Acquisition function. Range: one of: ucb, ei, pi, thompson. Default ucb.
acquisition: ucb
# UCB exploration weight kappa (paper: 2). Range: >= 0.0. Default 2.0.
kappa: 2.0
# GP prior mean. Range: one of: zero, constant, log_distance. Default: the profile's (best: zero).
# mean: zero
# Readings within floor_band_db of the scenario's receiver floor get floor_noise_factor x noise. Default: the
# profile's (best: true).
# floor_noise: true
# Band above the floor of floor_noise [dB]. Range: >= 0.0. Default: the profile's (best: 3.2).
# floor_band_db: 3.2
# Noise factor of floor readings. Range: >= 1.0. Default: the profile's (best: 10.0).
# floor_noise_factor: 10.0
# Random restarts of a cold hyperparameter fit. Range: >= 0. Default: the profile's (best: 3).
# restarts: 3
# Random restarts of a warm refit. Range: >= 0. Default: the profile's (best: 1).
# warm_restarts: 1
# Re-optimise the hyperparameters at least every k-th update. Range: >= 1. Default: the profile's (best: 10).
# refit_every: 10
# Also refit when the data grew by this fraction since the last refit (0 = off). Range: >= 0.0. Default: the profile's
# (best: 0.2).
# refit_growth: 0.2
# Refits start from the initial hyperparameters (true) or the last optimum. Default: the profile's (best: false).
# refit_cold: false
# L-BFGS-B iterations per start of a cold fit. Range: >= 1. Default: the profile's (best: 100).
# max_fit_iterations: 100
# L-BFGS-B iterations per start of a warm refit. Range: >= 1. Default: the profile's (best: 50).
# warm_max_fit_iterations: 50
# Exploitation step: target the small credible region's best cell. Default: the profile's (best: true).
# exploit: true
# Radius of the exploitation disc around the SME estimate [m]. Range: >= 0.0. Default: the profile's (best: 12.0).
# exploit_radius: 12.0
# Credible region: mu + beta sigma >= max(mu - beta sigma). Range: >= 0.0. Default: the profile's (best: 2.0).
# region_beta: 2.0
# Local exploitation step every k-th plan (0 = off). Range: >= 0. Default: the profile's (best: 1).
# local_every: 1
# Radius of the local exploitation step around the SME estimate [m]. Range: >= 0.0. Default: the profile's (best:
# 12.0).
# local_radius: 12.0
# Give a peak up after this many local steps without a new best reading (0 = never). Range: >= 0. Default: the
# profile's (best: 0).
# local_patience: 0
# Stop rule: SME within stop_radius for this many updates. Range: >= 1. Default: the profile's (best: 10).
# stop_window: 10
# Stop rule: SME radius [m]. Range: >= 0.0. Default: the profile's (best: 4.0).
# stop_radius: 4.0
# Stop rule: largest credible region radius [m]. Range: >= 0.0. Default: the profile's (best: 6.0).
# stop_region: 6.0
# Most jammer estimates the localizer reports per update (0 when every reading is at the floor). Range: >= 1. Default
# 4.
max_jammers: 4
# Keep searching for further jammers once the first estimate is measured out (docs/LOCALIZATION.md). Default: the
# profile's (best: true).
# search_jammers: true
# The search goes first to the unread cell of largest unexplained UCB among those whose posterior mean comes within this
# far of the floor and lobe tests, a bump the readings show (docs/LOCALIZATION.md); far below 0: off [dB]. Default 5.0.
search_evidence: 5.0
# Give that preference up after this many search plans on such cells that brought neither a new best reading nor a new
# estimate, until one comes (0 = never). Range: >= 0. Default 25.
search_evidence_patience: 25
# Before those, the search goes to the cell where one more jammer would explain the readings' excess over the found
# jammers' fitted envelopes best, when that lowers the sum of squared excesses by at least this many nominal noise
# variances (0 = off). Range: >= 0.0. Default 25.0.
search_scan_gain: 25.0
# A team sharing this model: robot names (YAML list, or one comma-separated string); each robot's pose is
# <name>/<robot_frame>, its acquisition map and target go to <name>/acquisition_raw for its own aucb_planner
# (docs/ROS.md "Teams"); absent = one robot at robot_frame.
# robots: robot_0,robot_1,robot_2
# Teams: coordinated (each robot plans around the targets of the robots before it: hallucinated readings, never the
# same target) or independent (every robot plans alone on the model). Range: one of: coordinated, independent. Default
# coordinated.
coordination: coordinated
# Teams: hallucinated readings per committed robot (gp_mapper commits the target only). Range: >= 1. Default 8.
team_hallucinations: 8
