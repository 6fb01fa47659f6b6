# jobs/shared/dual_ur5-left.yaml with motions checked every 0.02 rad (a part of the fine
# composite, verified with jobs/shared/dual_ur5-fine.yaml).
# The left arm of the real dual UR5 (../shared/robots/dual_ur5: not part of a clone; this job
# needs it) on its own: a part of the composite 12-joint roadmap (issue 13; bolt compose, then
# bolt verify on the composite with jobs/shared/dual_ur5.yaml). Its 6 joints are the planning
# joints; the other arm's links are left out of every check (ignore_passive_links), so the
# roadmap holds the arm's self collision and its collisions with the fixed bases; the arm-arm
# pairs are checked by the composite's product search. Same URDF, SRDF and motion resolution as
# the 12-joint job (bolt compose checks the model hash). Defaults for d >= 4: t = 3, body-centred lattice.
name: dual_ur5-left-fine
space:
  robot:
    urdf: ../../../shared/robots/dual_ur5/dual_ur5.urdf
    srdf: ../../../shared/robots/dual_ur5/dual_ur5.srdf
    joints: [left_shoulder_pan_joint, left_shoulder_lift_joint, left_elbow_joint, left_wrist_1_joint, left_wrist_2_joint, left_wrist_3_joint]
    ignore_passive_links: true
    motion_resolution: 0.02
algorithm:
  name: bolt
  max_failures: 15000
  coverage_failures: 5000
lattice:
  thin: auto
seed: 1
