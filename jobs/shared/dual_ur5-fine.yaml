# The 12-joint job of jobs/shared/dual_ur5.yaml with motions checked every 0.02 rad instead of
# 0.05 (as the UR5 cell job): the whole-robot checker of the fine composite
# (dual_ur5-left-fine.yaml, dual_ur5-right-fine.yaml; docs/BENCHMARKS.md, issue 13).
# The real dual UR5 (12 joints, meshes, self and arm-arm collision; ../shared/robots/dual_ur5: not
# part of a clone; this job needs it), built directly in 12-D (issue 13). Delta = 0.3 x extent,
# chosen with `bolt estimate`: at least 5.3e4 Delta balls cover its free space
# (docs/bench/issue13/estimate-dual_ur5.json), the same order as the UR5's 1.5e4 at the default
# 0.1; at 0.2 it is 7e6 and at 0.1 about 4e10, which no build can cover.
# No lattice: even thinned, its tile phase would check 1.4e10 points at this Delta.
name: dual_ur5-fine
space:
  robot:
    urdf: ../../../shared/robots/dual_ur5/dual_ur5.urdf
    srdf: ../../../shared/robots/dual_ur5/dual_ur5.srdf
    motion_resolution: 0.02
algorithm:
  name: bolt
  delta_fraction: 0.3
  max_failures: 15000
  coverage_failures: 5000
  switches:
    lattice: false
seed: 1
verify:
  # A closer look at each wrist (bolt verify's separated pairs): as on the UR5 cell, wrist_2
  # limited to +-pi leaves two pockets per wrist that a 128^3 grid of its three joints shows.
  separation_sets: [[left_wrist_1_joint, left_wrist_2_joint, left_wrist_3_joint], [right_wrist_1_joint, right_wrist_2_joint, right_wrist_3_joint]]
  separation_set_bins: 128
