# The paper's level2 map in 2-D (bolt), parameters of the paper's Table I.
name: level2-2d
space:
  map: ../../robots/maps/paper/level2.ppm
  dimension: 2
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
