format: ajl-scenario/1
name: munich_three_weak
frame_id: map
grid:
  resolution: 2.0
  origin: [-450.0, -400.0]
  size: [250, 250]
buildings: buildings.ply
heights: heights.csv
field: field.csv
jammers:
  - {position: [-267.000, 1.000, 3.000], tx_power_dbm: 30.0, frequency_hz: 1.57542e+09}
  - {position: [-135.000, -185.000, 3.000], tx_power_dbm: 30.0, frequency_hz: 1.57542e+09}
  - {position: [-283.000, -227.000, 3.000], tx_power_dbm: 20.0, frequency_hz: 1.57542e+09}
measurement:
  receiver_height: 1.5
  noise_variance: 2.5
  floor_dbm: -110.0
source: "Sionna RT 2.2.0 RadioMapSolver (llvm_ad_mono_polarized), scene munich, 1.0e+08 rays per jammer, depth 5, reflection on, diffraction on, refraction off, seed 1, 3 jammers 3 m above ground (30/30/20 dBm), each traced alone and summed in linear power (mW) before the floor, planar surface; spikes > 10.0 dB filtered (480), 504 Monte-Carlo holes filled, unreached and weaker cells at the floor; made by scripts/make_scenario.py"
