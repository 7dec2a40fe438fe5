# gp_mapper's reading counters and timings (topic ~status: after every reading, every update and at 1 Hz).
# Invariants: received == accepted + rejected and rejected == the sum of the rejected_* counters at every message;
# with the reading log on, logged == accepted; once the node is quiet, readings == accepted and queued == 0.
std_msgs/Header header
uint32 received               # reading messages received
uint32 accepted               # passed the checks (finite, on the map, transformable); logged and queued for the model
uint32 rejected               # refused readings, all reasons (the rejected_* counters below; each warned, throttled)
uint32 rejected_nonfinite     # NaN/inf position or rss_dbm, or |rss_dbm| > 1000
uint32 rejected_variance      # negative or infinite variance (0 and NaN mean "not reported" and are accepted)
uint32 rejected_off_map       # position outside the grid
uint32 rejected_transform     # no tf2 transform from the reading's frame into the map frame
uint32 rejected_stamp         # stamp older than ~max_reading_age or further than ~max_reading_future ahead of now
uint32 rejected_duplicate     # bit-identical to an accepted reading (a bag played twice; ~duplicate_window)
uint32 variance_not_reported  # accepted readings without a variance (0 or NaN): the model's nominal noise is used
uint32 logged                 # accepted readings written (and flushed) to the reading log (0 when it is off)
uint32 queued                 # accepted readings not yet in `readings` (in the node's queue or the running update)
uint32 outside_feasible       # readings in the model whose cell is an obstacle/courtyard (not in F)
uint32 readings               # readings in the model
uint32 pending                # readings in the model that no successful update has ingested yet (a failed update)
uint32 updates                # model updates since start/reset
uint32 refits                 # hyperparameter refits
uint32 fit_failures           # refits that kept the previous hyperparameters
uint32 jammers                # jammer estimates after the last update (~estimates jammers, ~jammers)
float64 last_update_ms        # wall time of the last update: GP + posterior + acquisition + output messages [ms]
time last_update_time         # when the last update finished (ROS time; 0 = none yet)
float64 p95_update_ms         # 95th percentile of the update time over the last update_window updates [ms]
float64 max_update_ms         # longest update over the same window [ms]
uint32 update_window          # updates in that window (at most ~timing_window)
uint32 rss_kb                 # the node's resident memory (VmRSS of /proc/self/status) [kB], refreshed at 1 Hz
string reading_log            # path of the append-only reading log ("" = disabled)
