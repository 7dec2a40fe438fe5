format: ajl-scenario/1
name: tiny_no_jammer
frame_id: map
grid:
  resolution: 2.0
  origin: [-70.0, -40.0]
  size: [60, 40]
buildings: buildings.ply
heights: heights.csv
field: field.csv
jammers: []
measurement:
  receiver_height: 1.5
  noise_variance: 2.5
  floor_dbm: -110.0
source: "no jammer: every free cell at the floor, no ray tracing; geometry from Sionna RT 2.2.0, scene simple_street_canyon; made by scripts/make_scenario.py --no-jammer"
