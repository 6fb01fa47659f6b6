# The default job (README): a small 2-D build on the paper's level3 map with a shorter
# termination (M = 2000) so it finishes in seconds; ends with a picture and a summary.
name: default-level3-2d
space:
  map: ../robots/maps/paper/level3.ppm
  dimension: 2
  clearance: 1.0
algorithm:
  name: bolt
  max_failures: 2000
  coverage_failures: 1000
seed: 1
verify:
  queries: 200
  seed: 7
