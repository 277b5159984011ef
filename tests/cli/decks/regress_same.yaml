# The small sphere checked against its golden mesh after writing, with tolerances wide enough
# for a change of the improvers that keeps the mesh's character (counts 5 %, rho 0.02, 3 deg).
tetfront: 1
name: regress_same
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizing:
  default: 0.3
regress:
  golden: ../../data/cli/small_sphere_mesh.msh
  count_rel: 0.05
  quality_abs: 0.02
  angle_deg: 3.0
  volume_rel: 0.001
  distance_rel: 0.05
output: [regress_same.msh]
report: false
