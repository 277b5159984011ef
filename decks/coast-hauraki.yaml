# The southern hemisphere, from a real shoreline: the Hauraki Gulf off Auckland (174.6-175.4 E,
# 36.4-37.0 S), with Waiheke and the other gulf islands, open to the Pacific at the grid's edges.
# GSHHG's high-resolution shoreline (gmt grdlandmask) on a 20" grid (about 500 x 620 m) in
# longitude/latitude, depths synthesised from the distance to the shore (scripts/coast-data: 3
# to 53 m). A GeoTIFF in EPSG:4326, projected to the UTM zone of the domain's centre, which is
# south of the equator: 60S (EPSG:32760, false northing 10,000 km).
tetfront: 1
name: coast-hauraki
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/hauraki-fine.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e5}
    crs: utm
    free_surface: 0.0
    min_depth: 2.0
  vertical_scale: 128        # 53 m deep, 70 km wide; the bed slopes by up to 0.009 (1.1 at 128)

sizing:
  default: 2000.0
  min: 384.0                 # depth_spacing_ratio 1.5 x min_depth 2 m x 128: the shore's walls

output:
  - coast-hauraki.msh
  - coast-hauraki.vtu
report: coast-hauraki.quality.json
