# The small sphere at another spacing against the same golden mesh: exit 7, files written.
tetfront: 1
name: regress_different
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizing:
  default: 0.5
regress:
  golden: ../../data/cli/small_sphere_mesh.msh
  count_rel: 0.05
output: [regress_different.msh]
report: false
