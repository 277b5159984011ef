# A reservoir in terrain: a 90 m elevation grid (as SRTM comes) of hills cut by a dendritic
# valley network, flooded below 160 m (decks/data/make_coastal_data.py). The lake has many arms
# that end in sharp tips, spurs standing out of the water as islands, and its shore is the
# contour of the terrain at the water level; depths up to about 60 m. What a modeller of a
# dammed river brings: coarse terrain, a jagged shoreline, and no bathymetry but the drowned
# terrain itself.
tetfront: 1
name: reservoir
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/reservoir.asc, values: elevation}
    outline:
      shoreline: {min_island_area: 5.0e4}   # islands under 5 ha (about 6 cells) dropped
      tag: land
    free_surface: 160.0      # the water level, in the grid's elevations
    min_depth: 1.5
    tags: {top: free_surface, bottom: seabed}
  vertical_scale: 8          # 60 m deep, arms 200-1500 m wide

sizing:
  default: 300.0
  min: 18.0                  # depth_spacing_ratio 1.5 x min_depth 1.5 m x 8: the shore's walls

output:
  - reservoir.msh
  - reservoir.vtu
report: reservoir.quality.json
