# field_simulator: publishes noisy jammer RSS readings (active_jammer_localization/RssReading) on `rss` at the
# robot pose from tf2 (map_frame -> base_frame): y = max(f(x), floor) + N(0, noise_variance).
# Every private (~) key with its range and default (src/ros/parameter_table.cpp; test_parameter_table checks this file
# against it). Commented keys: required (the launch file sets it) or optional (leave the key out for its meaning).

# Scenario directory (containing scenario.yaml) or the YAML file itself; the launch files set it. Required.
# scenario: /path/to/scenario
# Seed of the node's random choices (gp_mapper: GP restarts and Thompson sampling; aucb_planner: rm/ris; simulators:
# noise and cells); same seed and inputs, same outputs. Range: >= 0. Default 1.
seed: 1
# Frame of the pose lookup and of the readings; absent = the scenario's frame_id (usually map).
# map_frame: map
# Robot frame whose origin is the receiver position. Default base_link.
base_frame: base_link
# Readings per second [Hz]. Range: > 0.0. Default 1.0.
rate: 1.0
# Simulated noise variance (0 = noise-free); absent = the scenario's measurement.noise_variance [dB^2]. Range: >= 0.0.
# noise_variance: 2.5
# auto (field.csv when the scenario has one, else the built-in model), file or builtin. Range: one of: auto, file,
# builtin. Default auto.
field_source: auto
# Built-in model (log-distance + loss per building crossed): path-loss exponent gamma (2 = free space). Range: > 0.0.
# Default 2.0.
builtin_path_loss_exponent: 2.0
# Built-in model: loss per obstacle on the ray [dB]. Range: >= 0.0. Default 20.0.
builtin_wall_loss_db: 20.0
# Built-in model: obstacles beyond this count add no loss. Range: >= 0. Default 3.
builtin_max_walls: 3
