# A surface with a hole: the order stage must name the open edges and nothing may be written.
tetfront: 1
name: hole
domain:
  surfaces:
    - {file: ../../data/surface/hole.off, tag: wall}
sizing:
  default: 0.5
