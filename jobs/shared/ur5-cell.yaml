# The real UR5 (mesh model, ../shared/robots/ur5: not part of a clone; this job needs it) in a
# work cell (robots/scenes/ur5_cell.xml: a table under it, a wall beside it, a shelf board in
# front), so that many straight joint-space motions are blocked (issue 13). Joint-limited model
# (+-pi on every joint). The defaults for d >= 4: t = 3 (docs/STRETCH.md) and the body-centred
# lattice (lattice.pattern: auto; before 2026-12-25 the cubic lattice thinned at Delta).
name: ur5-cell
space:
  robot:
    urdf: ../../../shared/robots/ur5/ur5_joint_limited_robot.urdf
    srdf: ../../../shared/robots/ur5/ur5_joint_limited_robot.srdf
    scene: ../../robots/scenes/ur5_cell.xml
    motion_resolution: 0.02
algorithm:
  name: bolt
  max_failures: 15000
  coverage_failures: 5000
lattice:
  thin: auto
seed: 1
verify:
  # A closer look at the wrist (bolt verify's separated pairs): with wrist_2 limited to +-pi the
  # wrist has two pockets (wrist_1 near 1.5 rad, wrist_2 near +pi or -pi) that a 128^3 grid of
  # these three joints shows enclosed; the default grids are too coarse for them.
  separation_sets: [[wrist_1_joint, wrist_2_joint, wrist_3_joint]]
  separation_set_bins: 128
