# map_publisher: loads an ajl-scenario/1 scenario and publishes, latched, the obstacle grid on `map`
# (nav_msgs/OccupancyGrid) and the building model on `~buildings` (visualization_msgs/MarkerArray).
# All keys are private (~). Defaults are in the comments.

# Scenario directory (containing scenario.yaml) or the YAML file itself. Required; the launch file sets it.
# scenario: /path/to/scenario

# Frame of both messages. Default "": the scenario's frame_id (usually "map").
frame_id: ""
# A cell is an obstacle when its building height exceeds this [m]. Default 0.5 (SCENARIO_FORMAT.md).
obstacle_min_height: 0.5
# OctoMap voxel size [m]. Default 0.0 = half the grid resolution.
octree_resolution: 0.0
# Build the OctoMap and publish ~buildings. Default true.
publish_buildings: true
# Opacity of the building markers [0,1]. Default 0.9.
marker_alpha: 0.9
