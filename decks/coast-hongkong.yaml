# A shallow sea crowded with islands, from a real shoreline: Hong Kong from Lantau to Sai Kung
# (113.8-114.4 E, 22.15-22.55 N). GSHHG's high-resolution shoreline (gmt grdlandmask) on a 15"
# grid (about 430 x 460 m) in longitude/latitude, depths synthesised from the distance to the
# shore (scripts/coast-data: 2.5 to 32 m). 32 rings are traced, 18 islands over 0.2 km2 kept.
# A GeoTIFF in EPSG:4326, projected to the UTM zone of the domain's centre (50N).
tetfront: 1
name: coast-hongkong
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/hongkong-fine.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e5}
    crs: utm
    free_surface: 0.0
    min_depth: 2.0
  vertical_scale: 64         # 32 m deep, 62 km wide; the bed slopes by up to 0.009 (0.6 at 64)

sizing:
  default: 1500.0
  min: 192.0                 # depth_spacing_ratio 1.5 x min_depth 2 m x 64: the shore's walls

output:
  - coast-hongkong.msh
  - coast-hongkong.vtu
report: coast-hongkong.quality.json
