# An archipelago with channels one or two cells wide, from real shorelines: the Zadar islands
# (15.0-15.6 E, 43.7-44.2 N: Ugljan, Pašman, Dugi Otok and the Kornati) off the Croatian coast,
# open to the Adriatic at the grid's edges. GSHHG's high-resolution shoreline (gmt grdlandmask)
# on a 40" x 30" grid (about 890 x 925 m) in longitude/latitude, depths synthesised from the
# distance to the shore (scripts/coast-data: 3.6 to 73 m). The GeoTIFF says EPSG:4326;
# `crs: utm` projects it to the UTM zone of its centre, 33N (EPSG:32633).
tetfront: 1
name: coast-zadar
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/zadar-coarse.tif, values: depth}
    outline:
      shoreline: {min_island_area: 1.0e6}
    crs: utm
    free_surface: 0.0
    min_depth: 4.0
  vertical_scale: 32         # 73 m deep, channels 1-2 km wide

sizing:
  default: 1500.0
  min: 192.0                 # depth_spacing_ratio 1.5 x min_depth 4 m x 32: the shore's walls

output:
  - coast-zadar.msh
  - coast-zadar.vtu
report: coast-zadar.quality.json
