# map_publisher: loads an ajl-scenario/1 scenario and publishes, latched, the obstacle grid on `map`
# (nav_msgs/OccupancyGrid) and the building model on `~buildings` (visualization_msgs/MarkerArray).
# Every private (~) key with its range and default (src/ros/parameter_table.cpp; test_parameter_table checks this file
# against it). Commented keys: required (the launch file sets it) or optional (leave the key out for its meaning).

# Scenario directory (containing scenario.yaml) or the YAML file itself; the launch files set it. Required.
# scenario: /path/to/scenario
# Map frame of every output; absent = the scenario's frame_id (usually map).
# frame_id: map
# A cell is an obstacle when its building height exceeds this; the same value for every node [m]. Range: >= 0.0.
# Default 0.5.
obstacle_min_height: 0.5
# OctoMap voxel size; absent = half the grid resolution [m]. Range: > 0.0.
# octree_resolution: 1.0
# Build the OctoMap and publish ~buildings. Default true.
publish_buildings: true
# Opacity of the building markers. Range: [0.0, 1.0]. Default 0.9.
marker_alpha: 0.9
