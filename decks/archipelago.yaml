# Real-world-like coastal input: a 4 km x 3.2 km grid of elevations with five islands, two
# narrow channels (60 m and 40 m wide), 2 x 2-cell islets that min_island_area drops, and a
# NODATA mainland along the north with a lagoon behind its shore. The shoreline is derived from
# the grid; the water reaching the grid's edge is open sea.
tetfront: 1
name: archipelago
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/archipelago.asc, values: elevation}
    outline:
      shoreline: {min_island_area: 2000}
    free_surface: 0.0
    min_depth: 1.5
    # remesh_seabed (default true): the islands' shores fall ~17 m within a 20 m cell, a slope
    # of ~3.4 at z x 4; the plan lifted onto the bed had 10.8 deg there, the seabed remeshed in
    # the meshing space (nodes on the bed) 30.0, and the front closes without a regeneration.
  vertical_scale: 4          # 18 m deep, 4 km wide

sizing:
  default: 120.0
  # Down to depth_spacing_ratio (1.5) x min_depth 1.5 m x vertical scale 4 = 9 m at the shore
  # (its 6 m walls in the meshing space); a floor of 15 m (as before) leaves them at ~22 deg.
  min: 9.0
  clustering:
    # The channels: fine enough for a few elements across; the spacing grows away from them
    # by at most 0.3 m per m (growth 1.3).
    - at: [1180.0, 1700.0, -4.0]
      spacing: 20.0
    - at: [2300.0, 2900.0, -3.0]
      spacing: 15.0
  growth: 1.3

output:
  - archipelago.msh
  - archipelago.vtu
report: archipelago.quality.json
