# A 2D raster of float64 values at full precision, laid out like nav_msgs/OccupancyGrid:
# row-major, x index fastest, cell (0,0) at info.origin (lower-left corner), info.resolution metres per cell.
# gp_mapper publishes the acquisition map over the feasible set F with it (topic ~acquisition_raw) for aucb_planner;
# the OccupancyGrid topics (~acquisition etc.) are the scaled 0..100 copies for display.
std_msgs/Header header        # frame_id: the map frame; stamp: time of the update that produced it
nav_msgs/MapMetaData info     # width = nx, height = ny, resolution [m/cell], origin = lower-left corner
string layer                  # "acquisition", "mean", "stddev"
string unit                   # unit of data, e.g. "dBm" (UCB mu + kappa sigma), "dB"
float64[] data                # width * height values; NaN = no value (cells outside F); empty: see feasible32
float32[] feasible32          # when data is empty: one value per cell of the scenario's feasible set F, in F's order
                              #   (receivers load the same scenario), single precision: what a team robot's planner
                              #   needs, at 4 |F| instead of 8 width * height bytes (gp_mapper's /<robot>/acquisition_raw)
uint32 readings               # readings in the model that produced this grid
uint32 update                 # gp_mapper's update counter (increases by one per model update, 0 after reset)
bool has_target               # true: plan to `target` instead of the argmax of data (the localizer's
geometry_msgs/Point target    #   exploitation step chose it), map frame [m]
