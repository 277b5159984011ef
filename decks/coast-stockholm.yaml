# Many islands, from a real shoreline: the Stockholm archipelago (18.3-19.3 E, 59.05-59.55 N),
# from Lidingö out to Sandhamn. GSHHG's high-resolution shoreline (gmt grdlandmask) on a 30" x
# 15" grid (about 470 x 460 m) in longitude/latitude, depths synthesised from the distance to
# the shore (scripts/coast-data: 5 to 63 m). 59 rings are traced; 31 islands over 0.2 km2 are
# kept, with sounds one or two cells wide between them. A GeoTIFF in EPSG:4326, projected to
# the UTM zone of the domain's centre (34N).
tetfront: 1
name: coast-stockholm
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/stockholm-coarse.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e5}   # islands under 0.2 km2 (about one cell) are dropped
    crs: utm
    free_surface: 0.0
    min_depth: 2.0
  vertical_scale: 32         # 63 m deep, 57 km wide; the bed slopes by up to 0.026 (1.1 at 32)

sizing:
  default: 1000.0
  min: 96.0                  # depth_spacing_ratio 1.5 x min_depth 2 m x 32: the shore's walls

output:
  - coast-stockholm.msh
  - coast-stockholm.vtu
report: coast-stockholm.quality.json
