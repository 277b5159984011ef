# A river reach from an outline, in the manner of the paper's Figure 10: 3 km of meandering
# channel 120 m wide, its banks tagged `bank`, the upstream end `inflow`, the downstream end
# `outflow` (the outline file names each segment). The bed comes from scattered soundings
# (x y z elevations) gridded at 10 m.
tetfront: 1
name: river
units: m
seed: 1

domain:
  coastal:
    bathymetry: {file: data/river_soundings.xyz, values: elevation, cell_size: 10.0}
    outline: {file: data/river_outline.csv}
    free_surface: 0.0
    min_depth: 2.0           # the bed is >= 2 m deep at the banks; the soundings stop short of
                             # the reach's two ends, where no data (2 cells past the last) means min_depth: at 1 m those
                             # corners had 4 m walls under ~9 m plan edges (23 deg)
    # remesh_seabed (default true): the steep banks' bed remeshed in the meshing space (z x 4),
    # nodes on the bed: 24.7 deg lifted from the plan, 29.0 remeshed (docs/coastal.md).
  vertical_scale: 4          # 2-8 m deep, 120 m wide

sizing:
  default: 30.0

output:
  - river.msh
  - river.vtu
report: river.quality.json
