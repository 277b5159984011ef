tetfront: 1
domain:
  surfaces:
    - {file: no_such_surface.stl, tag: wall}
