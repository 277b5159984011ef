# A thin domain: 5 x 1 x 0.08, thickness 1/62 of its length (a shelf sea is thinner still).
# Its side faces are two spacings high: the surface remesher keeps the box edges exact and the
# faces' triangles near-equilateral (min angle ~32 deg).
tetfront: 1
name: thin-slab
domain:
  shapes:
    - {box: {min: [0, 0, 0], max: [5, 1, 0.08]}, tag: wall}
sizing:
  default: 0.04
output: [thin-slab.msh, thin-slab.vtu]
