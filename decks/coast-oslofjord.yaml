# A fjord, from a real shoreline: the inner Oslofjord (10.4-10.8 E, 59.55-59.95 N), through the
# Drøbak sound (about 1 km wide) to Oslo, open to the outer fjord at the grid's south edge.
# GSHHG's high-resolution shoreline (gmt grdlandmask) on a 15" x 7.5" grid (about 420 x 230 m)
# in longitude/latitude, depths synthesised from the distance to the shore with steep walls
# (scripts/coast-data: 12 to 155 m). An ESRI ASCII grid with its .prj (EPSG:4326), projected to
# the named UTM zone 32N.
tetfront: 1
name: coast-oslofjord
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/oslofjord-fine.asc, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e5}
    crs: EPSG:32632
    free_surface: 0.0
    min_depth: 10.0
  vertical_scale: 8          # 155 m deep, 5 km wide

sizing:
  default: 600.0
  min: 120.0                 # depth_spacing_ratio 1.5 x min_depth 10 m x 8: the shore's walls

output:
  - coast-oslofjord.msh
  - coast-oslofjord.vtu
report: coast-oslofjord.quality.json
