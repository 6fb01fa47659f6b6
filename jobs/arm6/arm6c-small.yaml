# arm6-small on robots/arm6c: the same arm with continuous shoulder pan and wrist joints (the
# roadmap wraps round on them: distances are the shorter arc, motions go the shorter way, the
# lattice spreads 5 points evenly round each circle). Budget of 20000 samples, as arm6-small.
# Used by the end-to-end tests of continuous joints.
name: arm6c-small
space:
  robot:
    urdf: ../../robots/arm6c/arm6c.urdf
    srdf: ../../robots/arm6c/arm6c.srdf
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
