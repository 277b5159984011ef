# The inner Oslofjord's coarse grid: an ESRI ASCII grid whose .prj says EPSG:4326, projected to
# the named UTM zone 32N; the log and the report name the CRS.
tetfront: 1
name: fjord
domain:
  coastal:
    bathymetry: {file: ../../../decks/data/coast/oslofjord-coarse.asc, values: depth}
    outline: {shoreline: {min_island_area: 1.0e6}}
    min_depth: 10.0
    crs: EPSG:32632
  vertical_scale: 8
sizing: {default: 1500.0, min: 120.0}
output: [fjord.msh]
report: fjord.quality.json
