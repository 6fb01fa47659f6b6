# Tile phase of the real dual UR5 (12 joints, meshes; ../shared/robots/dual_ur5: not part of a
# clone; this job needs it): the first 1000 tiles of a 1.2 rad lattice, spooled to OUT.tiles
# (lattice.spool: the tile phase's memory stays flat).
name: dual_ur5-tiles
space:
  robot:
    urdf: ../../../shared/robots/dual_ur5/dual_ur5.urdf
    srdf: ../../../shared/robots/dual_ur5/dual_ur5.srdf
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
