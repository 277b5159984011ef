# A coastal bay from a bathymetry grid, in the manner of the paper's Figure 9: 4 km x 3 km, open
# to the sea in the west, 30 m deep offshore, two islands. The outline is the grid's own
# shoreline at the free surface; where the water reaches the edge of the grid the boundary is
# tagged open_sea. Land cells are NODATA, as in masked survey grids.
tetfront: 1
name: bay
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/bay.asc, values: depth}
    outline:
      shoreline: {min_island_area: 5000, open_tag: open_sea}
      tag: land
    free_surface: 0.0
    min_depth: 2.0           # the shoreline is a 2 m wall, not a zero-thickness edge
    tags: {top: free_surface, bottom: seabed}
    # remesh_seabed (default true): the seabed is remeshed in the meshing space (z x 8), nodes
    # on the bed; the plan lifted onto the bed had 23.6 deg there, now 30.7 (docs/coastal.md).
  vertical_scale: 8          # 30 m deep, 4 km wide: mesh with z x 8, write true coordinates

sizing:
  default: 150.0
  # The shore is a 2 m wall, 16 m high in the meshing space (x 8): its triangles keep >= 25 deg
  # only under plan edges of at most ~2 x that, so the spacing near the shore falls to
  # depth_spacing_ratio (1.5) x 2 m x 8 = 24 m. A floor above that (this deck had 50) would
  # leave the walls at ~17 deg.
  min: 24.0
  max: 200.0
  clustering:
    # Near the islands: the Courant condition, dl = sqrt(g h) dt / C with h read from the
    # bathymetry under the node.
    - at: [1700.0, 1650.0, -5.0]
      courant: {C: 0.9, dt: 6.0}
    - at: [2500.0, 1050.0, -5.0]
      courant: {C: 0.9, dt: 6.0}

output:
  - bay.msh
  - bay.vtu
report: bay.quality.json
