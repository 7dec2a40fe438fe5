# field_simulator: publishes noisy jammer RSS readings (active_jammer_localization/RssReading) on `rss` at the
# robot pose from tf2 (map_frame -> base_frame): y = max(f(x), floor) + N(0, noise_variance).
# All keys are private (~). Defaults are in the comments.

# Scenario directory (containing scenario.yaml) or the YAML file itself. Required; the launch file sets it.
# scenario: /path/to/scenario

# Frame of the pose lookup and of the readings. Default "": the scenario's frame_id (usually "map").
map_frame: ""
# Robot frame whose origin is the receiver position. Default "base_link".
base_frame: base_link
# Readings per second [Hz]. Default 1.0.
rate: 1.0
# Seed of the noise generator; same seed and poses, same readings. Default 1.
seed: 1
# Noise variance [dB^2]; negative = the scenario's measurement.noise_variance (2.5 by default). Default -1.
noise_variance: -1.0
# Which field: "auto" (field.csv when the scenario has one, else the built-in model), "file", "builtin".
# Default "auto".
field_source: auto
# Built-in model (log-distance path loss + loss per building crossed, OctoMap ray casting):
# path-loss exponent gamma (2 = free space). Default 2.0.
builtin_path_loss_exponent: 2.0
# Loss per obstacle (run of occupied voxels) on the jammer -> receiver segment [dB]. Default 20.0.
builtin_wall_loss_db: 20.0
# Obstacles beyond this count add no further loss. Default 3.
builtin_max_walls: 3
