# The dBm (or dB) scale of a display grid published as nav_msgs/OccupancyGrid (0..100):
# value = min + (occupancy / 100) * (max - min); occupancy -1 = no value (outside F).
std_msgs/Header header
string layer                  # "mean", "stddev", "acquisition"
string unit                   # "dBm" (mean, acquisition), "dB" (stddev)
float64 min                   # value of occupancy 0
float64 max                   # value of occupancy 100
