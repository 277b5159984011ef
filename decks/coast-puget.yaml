# A deep estuary, from a real shoreline: Puget Sound from Seattle to Tacoma (122.8-122.2 W,
# 47.2-48.0 N), with Vashon and Bainbridge islands, open to the north. GSHHG's high-resolution
# shoreline (gmt grdlandmask) on a 30" grid (about 630 x 930 m) in longitude/latitude, depths
# synthesised from the distance to the shore with steep sides (scripts/coast-data: 9 to 200 m).
# A GeoTIFF in EPSG:4326, projected to the UTM zone of the domain's centre (10N).
tetfront: 1
name: coast-puget
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/puget-coarse.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e5}
    crs: utm
    free_surface: 0.0
    min_depth: 5.0
  vertical_scale: 16         # 200 m deep, 45 km wide; the bed slopes by up to 0.058 (0.9 at 16)

sizing:
  default: 1500.0
  min: 120.0                 # depth_spacing_ratio 1.5 x min_depth 5 m x 16: the shore's walls

output:
  - coast-puget.msh
  - coast-puget.vtu
report: coast-puget.quality.json
