format: ajl-scenario/1
name: etoile_two_close
frame_id: map
grid:
  resolution: 2.0
  origin: [-320.0, -180.0]
  size: [200, 200]
buildings: buildings.ply
heights: heights.csv
field: field.csv
jammers:
  - {position: [-95.000, 95.000, 3.000], tx_power_dbm: 30.0, frequency_hz: 1.57542e+09}
  - {position: [-55.000, 65.000, 3.000], tx_power_dbm: 30.0, frequency_hz: 1.57542e+09}
measurement:
  receiver_height: 1.5
  noise_variance: 2.5
  floor_dbm: -110.0
source: "Sionna RT 2.2.0 RadioMapSolver (llvm_ad_mono_polarized), scene etoile, 1.0e+08 rays per jammer, depth 5, reflection on, diffraction on, refraction off, seed 1, 2 jammers 3 m above ground (30/30 dBm), each traced alone and summed in linear power (mW) before the floor, planar surface; spikes > 10.0 dB filtered (242), 130 Monte-Carlo holes filled, unreached and weaker cells at the floor; made by scripts/make_scenario.py"
