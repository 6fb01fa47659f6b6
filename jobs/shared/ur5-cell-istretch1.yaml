# jobs/shared/ur5-cell.yaml with the former interface rule (issue 13): an interface edge is
# skipped only when the graph joins its ends by a path no longer than it (interface_stretch 1,
# the paper's L1 relaxation), instead of the d >= 4 default (auto: t, 3). The baseline of the
# interface-stretch rows in docs/BENCHMARKS.md. Needs ../shared/robots/ur5 (not part of a clone).
name: ur5-cell-istretch1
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
  interface_stretch: 1
lattice:
  thin: auto
seed: 1
