# A strongly graded mesh: spacing 0.2 on the sphere, 0.01 at a clustering node inside (20x).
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
