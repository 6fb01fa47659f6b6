# Tile phase of the 12-DOF dual arm (robots/dual_arm12, both_arms group, self-collision
# between and within the arms). A uniform beta lattice would have 17^12 = 6e14 points; with
# 1.2 rad spacing there are 6 points per joint (6^12 = 2.2e9 points, 531441 tiles of 2^12):
# this job checks the first 1000 tiles (budget.max_tiles) and stops with "budget reached".
# lattice.spool keeps the tile results in OUT.tiles, not in memory (peak RSS 32 MiB at 100 and
# at 1000 tiles; 120 MiB and 1079 MiB merged in memory: docs/BENCHMARKS.md "Memory").
name: dual_arm12-tiles
space:
  robot:
    urdf: ../../robots/dual_arm12/dual_arm12.urdf
    srdf: ../../robots/dual_arm12/dual_arm12.srdf
    group: both_arms
    motion_resolution: 0.05
algorithm:
  name: bolt
  switches:
    lattice_edges: true
lattice:
  spacing: 1.2
  tile_size: 2
  spool: true
budget:
  max_tiles: 1000
seed: 1
