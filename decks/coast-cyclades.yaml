# A sea with an archipelago, from a real shoreline on a coarse grid: the central Aegean (the
# Cyclades, between Attica, Evia and the Dodecanese), like the real sea of issue 12: 121 x 92
# cells of 100" x 80" (about 2.5 km) in longitude/latitude, GSHHG's high-resolution shoreline
# (gmt grdlandmask), depths synthesised from the distance to the shore (scripts/coast-data: 6 to
# 1,330 m), straits one or two cells wide between the islands. A GeoTIFF in EPSG:4326,
# projected to the UTM zone of the domain's centre (35N).
tetfront: 1
name: coast-cyclades
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/coast/cyclades-coarse.tif, values: depth}
    outline:
      shoreline: {min_island_area: 2.0e7}   # islands under 20 km2 (about 3 cells) are dropped
    crs: utm
    free_surface: 0.0
    min_depth: 10.0
  # 1,330 m deep, 300 km wide. The bed slopes by up to 0.066 (95 % of the water): at 32 that is
  # 2.1 in the meshing space; at 200 (256) it is 16.9, the lifted bed has 1.4 deg triangles and
  # the front cannot close (docs/coastal.md, choosing the vertical scale).
  vertical_scale: 32

sizing:
  default: 6000.0
  min: 480.0                 # depth_spacing_ratio 1.5 x min_depth 10 m x 32: the shore's walls

output:
  - coast-cyclades.msh
  - coast-cyclades.vtu
report: coast-cyclades.quality.json
