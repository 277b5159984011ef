# The river of decks/river.yaml with one reach refined after the front, in the manner of the
# paper's Figure 10(c): the tets of x in [1000, 1600] m divided twice (1:8 each time, the
# neighbours closed), and the tets at the inflow once, then repaired and smoothed with the rest. The same division of a mesh
# already written: tetfront refine river.msh --box 1000,-400,-50,1600,400,10 --levels 2
#   --deck decks/river.yaml -o river-fine.msh
tetfront: 1
name: river-reach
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

refine:
  regions:
    - box: [[1000, -400, -50], [1600, 400, 10]]   # the whole width and depth of the reach
      levels: 2                                    # edges a quarter of the reach's spacing
  boundaries:
    - {tag: inflow, levels: 1}                     # the tets at the inflow, halved once

output:
  - river-reach.msh
  - river-reach.vtu
report: river-reach.quality.json
