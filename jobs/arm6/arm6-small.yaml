# A small 6-DOF build of robots/arm6 (self-collision only) that takes seconds: a coarse
# lattice (1.5 rad: 5 points per joint, 15625 points in 729 tiles of 2^6) and a budget of
# 20000 random samples (a 6-D build this coarse does not reach M failures in minutes: it
# ends "budget reached"). Used by the end-to-end tests: 1 and 2 threads give the same roadmap.
name: arm6-small
space:
  robot:
    urdf: ../../robots/arm6/arm6.urdf
    srdf: ../../robots/arm6/arm6.srdf
    group: arm
    motion_resolution: 0.05
algorithm:
  name: bolt
  delta_fraction: 0.15
  max_failures: 300
  coverage_failures: 150
  switches:
    lattice_edges: true
lattice:
  spacing: 1.5        # rad on every joint: 5 points per joint over [-pi, pi]
  tile_size: 2        # 2^6 = 64 points per tile
budget:
  max_samples: 20000
seed: 1
