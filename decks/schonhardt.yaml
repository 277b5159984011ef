# The Schönhardt prism: a twisted triangular prism that no tetrahedrization of its own six
# vertices can fill. The front must close it with a Steiner point inside (reported in the log).
tetfront: 1
name: schonhardt
domain:
  surfaces:
    - {file: data/schonhardt.off, tag: wall}
# The run checks itself against its golden mesh after writing (exit 7 if it has drifted beyond
# these tolerances; `tetfront compare` prints the same table).
regress:
  golden: data/schonhardt.golden.msh
  mesh: schonhardt.msh
  count_rel: 0.1
  quality_abs: 0.05
  angle_deg: 5.0
  volume_rel: 1.0e-9
  distance_rel: 0.05
output: [schonhardt.msh, schonhardt.vtu]
