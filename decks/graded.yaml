# A strongly graded mesh: spacing 0.2 by default, 0.01 at a clustering node inside (20x). The
# sphere's surface is meshed at the same field, so it is finer on the side near the node (edges
# down to ~0.07 there, ~0.16 on the far side: the node pulls the interpolated field down).
tetfront: 1
name: graded
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizing:
  default: 0.2
  clustering:
    - {at: [0.3, 0.0, 0.0], spacing: 0.01}   # phantom node: never in the mesh
seeding:
  interval: 0.01       # one interrogation interval for the whole box (8 M points)
output: [graded.msh, graded.vtu]
