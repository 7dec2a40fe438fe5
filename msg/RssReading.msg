# One received-power reading of the jammer signal (field_simulator publishes it; the localiser consumes it).
# header.frame_id: frame of `position` (the map frame); header.stamp: time of the robot pose of the reading.
std_msgs/Header header
# Receiver position [m] in header.frame_id (z = ground + receiver height).
geometry_msgs/Point position
# Received jammer power [dBm] (at the receiver floor when the jammer is too weak to be seen).
float64 rss_dbm
# Variance of the reading's noise [dB^2], > 0. 0 (or NaN) = not reported: the model uses the scenario's nominal noise
# (measurement.noise_variance; gp_mapper's ~noise_variance when set). No real sensor reports a noise-free reading,
# so 0 cannot be mistaken for a value; it stays for compatibility with recorded bags and drivers (see docs/ROS.md).
float64 variance
