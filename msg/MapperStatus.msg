# gp_mapper's reading counters and timings (topic ~status, published after every reading batch and at 1 Hz).
std_msgs/Header header
uint32 received               # reading messages received
uint32 accepted               # accepted into the model (and the reading log)
uint32 rejected_nonfinite     # NaN/inf position, rss_dbm or variance (warned, counted)
uint32 rejected_off_map       # position outside the grid (warned, counted)
uint32 rejected_transform     # no tf2 transform from the reading's frame into the map frame (warned, counted)
uint32 outside_feasible       # accepted readings whose cell is an obstacle/courtyard (not in F)
uint32 readings               # readings in the model
uint32 pending                # accepted readings waiting for the next update
uint32 updates                # model updates since start/reset
uint32 refits                 # hyperparameter refits
uint32 fit_failures           # refits that kept the previous hyperparameters
float64 last_update_ms        # wall time of the last update: GP + posterior + acquisition [ms]
string reading_log            # path of the append-only reading log ("" = disabled)
