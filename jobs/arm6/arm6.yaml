# The 6-DOF arm (robots/arm6, self-collision) built to termination with the paper's M.
# Delta = 0.1 x extent = 1.539 rad gives beta = 0.497 rad, 13 points per joint and
# 13^6 = 4.8 million lattice points; a spacing of 0.8 rad keeps 8 per joint (262,144 points,
# 4096 tiles of 4^6) and leaves the gaps to the random sampling (README "Sizing a lattice").
name: arm6
space:
  robot:
    urdf: ../../robots/arm6/arm6.urdf
    srdf: ../../robots/arm6/arm6.srdf
    group: arm
    motion_resolution: 0.02
algorithm:
  name: bolt
  max_failures: 15000
  coverage_failures: 5000
  switches:
    lattice_edges: true
lattice:
  spacing: 0.8
  tile_size: 2
parallel:
  threads: 0
seed: 1
