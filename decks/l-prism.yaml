# An L-shaped prism: a re-entrant (concave) edge, where a front must not cut the corner.
tetfront: 1
name: l-prism
domain:
  surfaces:
    - {file: data/l-prism.off, tag: wall}
sizing:
  default: 0.1
output: [l-prism.msh, l-prism.vtu]
