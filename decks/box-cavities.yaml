# A 2 x 2 x 2 tank with two spherical cavities. A shape inside another shape is a hole in the
# volume: the two spheres become inner boundaries tagged `obstacle`.
tetfront: 1
name: box-cavities

domain:
  shapes:
    - {box: {min: [-1, -1, -1], max: [1, 1, 1]}, tag: walls}
    - {sphere: {center: [-0.5, 0, 0], radius: 0.4}, tag: obstacle, spacing: 0.05}
    - {sphere: {center: [0.5, 0, 0], radius: 0.4}, tag: obstacle, spacing: 0.05}

sizing:
  default: 0.1           # on the box and in the volume; a shape's own spacing (0.05 on the spheres) bounds it on its surface
  growth: 1.3

output:
  - box-cavities.msh                       # MSH 2.2
  - {file: box-cavities-v4.msh, format: msh41}
  - box-cavities.vtu
