format: ajl-scenario/1
name: munich_large
frame_id: map
grid:
  resolution: 2.0
  origin: [-450.0, -450.0]
  size: [350, 350]
buildings: buildings.ply
heights: heights.csv
field: field.csv
jammer:
  position: [-150.000, -190.000, 3.000]
  tx_power_dbm: 30.0
  frequency_hz: 1.57542e+09
measurement:
  receiver_height: 1.5
  noise_variance: 2.5
  floor_dbm: -110.0
source: "Sionna RT 2.2.0 RadioMapSolver (llvm_ad_mono_polarized), scene munich, 1.0e+08 rays, depth 5, reflection on, diffraction on, refraction off, seed 1, jammer 3.0 m above ground, planar surface; spikes > 10.0 dB filtered (141), 238 Monte-Carlo holes filled, unreached and weaker cells at the floor; made by scripts/make_scenario.py"
