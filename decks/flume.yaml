# A multi-piece STL input: a laboratory flume (10 m x 4 m x 2 m) given as six open patches, one
# file and one tag each, that meet along shared edges (welded), and a submerged block in a
# seventh file (a cavity). Every output boundary face carries its patch's tag, for the solver's
# boundary conditions. decks/data/make_flume.py says how the files were made.
tetfront: 1
name: flume
units: m
seed: 1

domain:
  surfaces:
    - {file: data/flume/bed.stl, tag: bed}
    - {file: data/flume/surface.stl, tag: free_surface}
    - {file: data/flume/wall_south.stl, tag: wall}
    - {file: data/flume/wall_north.stl, tag: wall}
    - {file: data/flume/inlet.stl, tag: inflow}
    - {file: data/flume/outlet.stl, tag: outflow}
    - {file: data/flume/block.stl, tag: obstacle}

sizing:
  default: from_surface      # the patches' 0.25 m facets

output:
  - flume.msh
  - flume.vtu
report: flume.quality.json
