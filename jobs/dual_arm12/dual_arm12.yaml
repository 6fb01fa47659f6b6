# The 12-DOF dual arm with a coarse lattice (3 points per joint: 531441 points) and the paper's
# termination. See README "Sizing a lattice" for what each spacing costs.
name: dual_arm12
space:
  robot:
    urdf: ../../robots/dual_arm12/dual_arm12.urdf
    srdf: ../../robots/dual_arm12/dual_arm12.srdf
    group: both_arms
    motion_resolution: 0.05
algorithm:
  name: bolt
  max_failures: 15000
  coverage_failures: 5000
  switches:
    lattice_edges: true
lattice:
  spacing: 2.5
  tile_size: 2
budget:
  max_seconds: 36000
seed: 1
