# The real Franka Panda (7 joints, convex mesh model; ../shared/robots/panda: not part of a clone;
# this job needs it), planning group panda_arm, in the same work cell as the UR5
# (robots/scenes/ur5_cell.xml: table, wall, shelf board). The d >= 4 defaults: t = 3 and the
# body-centred lattice (docs/STRETCH.md).
name: panda
space:
  robot:
    urdf: ../../../shared/robots/panda/panda.urdf
    srdf: ../../../shared/robots/panda/panda.srdf
    group: panda_arm
    scene: ../../robots/scenes/ur5_cell.xml
    motion_resolution: 0.02
algorithm:
  name: bolt
  max_failures: 15000
  coverage_failures: 5000
seed: 1
