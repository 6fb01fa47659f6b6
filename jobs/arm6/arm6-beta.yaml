# The 6-DOF arm (robots/arm6, self-collision) with the paper's lattice: spacing beta = 0.497
# rad (Delta = 0.1 x extent = 1.539), 13 points per joint, 13^6 = 4.8 million lattice points in
# 15625 tiles of 3^6; lattice neighbours joined directly. A lattice this fine covers the free
# space, so the random phase (to M = 15000 consecutive failures) only works near collisions.
name: arm6-beta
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
  tile_size: 3
seed: 1
