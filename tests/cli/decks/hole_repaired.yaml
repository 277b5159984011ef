# The same holed cube with the opt-in repair: the hole is closed, reported, and meshed.
tetfront: 1
name: hole_repaired
domain:
  surfaces:
    - {file: ../../data/surface/hole.off, tag: wall}
  repair: {max_hole_edges: 8}
sizing:
  default: 0.5
output: [hole_repaired.msh]
