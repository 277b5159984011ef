# Two facets that cross: the order stage must name them and nothing may be written.
tetfront: 1
name: self_intersection
domain:
  surfaces:
    - {file: ../../data/surface/self_intersection.off, tag: wall}
sizing:
  default: 0.5
