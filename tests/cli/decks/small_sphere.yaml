# A small analytic sphere: the whole pipeline in a second, for the CLI tests.
tetfront: 1
name: small_sphere
domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizing:
  default: 0.3
output:
  - small_sphere.msh
  - {file: small_sphere_v4.msh, format: msh41}
  - small_sphere.vtu
  - small_sphere.mesh
  - small_sphere.node
