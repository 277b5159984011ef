# The Schönhardt prism: a twisted triangular prism that no tetrahedrization of its own six
# vertices can fill. The front must close it with a Steiner point inside (reported in the log).
tetfront: 1
name: schonhardt
domain:
  surfaces:
    - {file: data/schonhardt.off, tag: wall}
output: [schonhardt.msh, schonhardt.vtu]
