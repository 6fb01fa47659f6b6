# The real UR5 (mesh model, ../shared/robots/ur5: not part of a clone; this job needs it).
# Joint-limited variant (+-pi). Same lattice choice as jobs/arm6/arm6.yaml.
name: ur5
space:
  robot:
    urdf: ../../../shared/robots/ur5/ur5_joint_limited_robot.urdf
    srdf: ../../../shared/robots/ur5/ur5_joint_limited_robot.srdf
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
seed: 1
verify:
  # A closer look at the wrist (bolt verify's separated pairs): wrist_2 limited to +-pi leaves
  # two pockets that a 128^3 grid of the three wrist joints shows (as in jobs/shared/ur5-cell.yaml).
  separation_sets: [[wrist_1_joint, wrist_2_joint, wrist_3_joint]]
  separation_set_bins: 128
