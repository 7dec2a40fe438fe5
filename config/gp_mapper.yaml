# gp_mapper: the GP node. Subscribes `readings` (active_jammer_localization/RssReading), keeps the GP surrogate of the
# received jammer power (localization::JammerLocalizer) and publishes ~mean, ~stddev, ~acquisition (OccupancyGrid
# 0..100, dBm scale on ~<layer>_scale), ~acquisition_raw (FloatGrid, full precision), ~estimate (SME),
# ~estimate_boe, ~estimate_theta, ~estimates, ~markers and ~status. All keys are private (~); defaults in comments.

# Scenario directory (containing scenario.yaml) or the YAML file itself. Required; the launch file sets it.
# scenario: /path/to/scenario

# Map frame of every output; readings in another frame are transformed into it with tf2. Default "": the
# scenario's frame_id (usually "map").
frame_id: ""
# How long to wait for a reading's transform [s]. Default 0.2.
tf_timeout: 0.2
# Robot frame: its pose (frame_id -> robot_frame, latest tf2) tells the model where the robot is, for the local
# exploitation step (target next to the peak only when the peak is within one iteration's budget). Without a
# transform the model keeps its last agent cell. Default "base_link".
robot_frame: base_link
# Update the model (and publish) after this many new accepted readings. Default 1 (lowest latency). The paper
# measures b_n = 2 readings per iteration; a robot reading at 1-10 Hz may prefer 5-20.
min_batch: 1
# Readings needed before the first update (the GP needs a few points). Default 3.
min_readings: 3
# A partial batch is ingested after waiting this long [s]. Default 2.0.
max_wait: 2.0
# Append every accepted reading (and update/reset marks) to the reading log. Default true.
log_readings: true
# Reading log path. Default "": $ROS_HOME/active_jammer_localization/<node>_readings.csv (ROS_HOME = ~/.ros).
reading_log: ""
# Replay this reading log or ~save file at start (its events after the last reset). Default "": start empty.
# With the reading log's own path the node continues where it stopped.
resume_from: ""
# Default file of ~save and ~load. Default "": <reading_log>.save.
save_path: ""
# Height of the display grids [m] (above the obstacle map in rviz). Default 0.05.
display_z: 0.05
# Marker sizes [m]. Defaults 1.2 and 3.0.
marker_reading_size: 1.2
marker_estimate_size: 3.0
# A cell is an obstacle when its building height exceeds this [m]. Default 0.5 (must match map_publisher).
obstacle_min_height: 0.5

# --- The localizer (localization::LocalizerParams). `profile` sets them all; any key below overrides it. ---
# "best" (zero mean, floor noise, warm refits, exploitation and local exploitation steps) or "paper" (the paper's
# exact loop).
profile: best
# GP acquisition: ucb | ei | pi | thompson. Default ucb.
acquisition: ucb
# UCB exploration weight kappa [-]. Default 2 (paper).
kappa: 2.0
# Random seed of the GP restarts and Thompson sampling. Same seed + same readings = same maps. Default 1.
seed: 1
# Other keys (profile values unless set): mean (zero|constant|log_distance), noise_variance [dB^2, <= 0 = the
# scenario's], floor_noise, floor_band_db, floor_noise_factor, restarts, warm_restarts, refit_every, refit_growth,
# refit_cold, max_fit_iterations, exploit, exploit_radius [m], region_beta, local_every (0 = off),
# local_radius [m], local_patience (0 = never give up), stop_window, stop_radius [m],
# stop_region [m], readings_per_iteration, budget_steps, lambda_len, lambda_info, connectivity (the last five only
# shape the exploitation target; aucb_planner plans).
