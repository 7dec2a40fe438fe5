# One jammer of gp_mapper's estimate list (map frame, metres; docs/LOCALIZATION.md, "Several jammers").
geometry_msgs/Point boe       # best reading of the jammer's peak (cell centre): the reported position
geometry_msgs/Point sme       # peak of the posterior mean (cell centre)
float64 peak_dbm              # the BOE reading [dBm]
float64 prominence_db         # posterior mean at the peak over its saddle [dB]
float64 region_radius_m       # credible-region radius around the SME [m]; NaN without variance
float64 confidence            # probability of a jammer at the SME under the posterior, in [0, 1]; NaN without variance
