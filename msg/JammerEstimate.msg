# Every jammer position estimate of gp_mapper after one model update (map frame, metres).
std_msgs/Header header
geometry_msgs/Point sme       # surrogate estimate: argmax of the GP mean over F (cell centre)
bool sme_valid
geometry_msgs/Point boe       # best observed: cell of the highest reading so far
bool boe_valid
float64 boe_rss_dbm           # that highest reading [dBm]
geometry_msgs/Point theta     # source position learned by the physics (log-distance) mean; only with that mean
bool theta_valid
float64 region_radius_m       # credible-region radius around the SME estimate [m]; NaN without variance
uint32 region_cells           # cells of F in the credible region
bool stop                     # the localizer's stop rule holds (estimate stable, region small)
uint32 readings               # readings in the model
uint32 update                 # update counter
# Every jammer the localizer reports, strongest first: 0 (every reading near the floor) to ~max_jammers. The first is
# the single estimate above (its boe, sme and region radius).
Jammer[] jammers
