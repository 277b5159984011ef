# A large estuary with many arms, from a real shoreline: the middle Chesapeake Bay (76.7-75.9 W,
# 37.85-38.65 N), from the Potomac's mouth across to the Choptank and the Nanticoke, open to the
# rest of the bay at the grid's north and south edges. GSHHG's high-resolution shoreline
# (gmt grdlandmask) on a 30" grid in longitude/latitude, depths synthesised from the distance to
# the shore (scripts/coast-data: 1.6 to 26 m). The GeoTIFF says EPSG:4326; `crs: utm` projects
# it to the UTM zone of its centre, 18N (EPSG:32618), and the mesh is written in it.
tetfront: 1
name: coast-chesapeake
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/chesapeake-fine.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e6}
    crs: utm
    free_surface: 0.0
    min_depth: 2.0
  vertical_scale: 128        # 26 m deep, 70 km wide

sizing:
  default: 3000.0
  min: 384.0                 # depth_spacing_ratio 1.5 x min_depth 2 m x 128: the shore's walls

output:
  - coast-chesapeake.msh
  - coast-chesapeake.vtu
report: coast-chesapeake.quality.json
