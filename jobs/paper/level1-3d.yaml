# The paper's level1 map in 3-D (bolt), parameters of the paper's Table I.
name: level1-3d
space:
  map: ../../robots/maps/paper/level1.ppm
  dimension: 3
  clearance: 1.0
algorithm:
  name: bolt
  delta_fraction: 0.1
  dense_delta_fraction: 0.1
  stretch: auto
  max_failures: 15000
  coverage_failures: 5000
seed: 1
verify:
  queries: 1000
  seed: 7
