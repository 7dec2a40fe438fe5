# Tiny fixture for the map_publisher rostest and the docs (30 x 20 cells of 2 m).
# Block A: cells i 2..6, j 2..5 (20 cells, 12 m); ring B: 5 x 5 cells at i 10..14, j 8..12 around a closed
# 3 x 3 courtyard (16 cells, 20 m); tower C: i 20..21, j 14..16 (6 cells, 35 m). 42 obstacle cells.
format: ajl-scenario/1
name: small
frame_id: map
grid:
  resolution: 2.0
  origin: [0.0, 0.0]
  size: [30, 20]
heights: heights.csv
measurement:
  receiver_height: 1.5
  noise_variance: 2.5
source: "hand-made fixture, see comment"
