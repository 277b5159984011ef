# Remeshing a CAD export: a cylindrical tank (radius 1 m, height 1.5 m) given as 96 slivers
# (decks/data/make_tank.py). domain.remesh meshes its surface again at the deck's spacing on a
# smooth surface through the facets (triangular Bezier patches): the new nodes on the side lie
# on the round cylinder, not on the 24 flat facets; the rims (creases over 30 degrees) and the
# flat caps are kept.
tetfront: 1
name: tank
units: m
seed: 1

domain:
  surfaces:
    - {file: data/tank.stl, tag: wall}
  remesh: {feature_angle: 30}

sizing:
  default: 0.1

output:
  - tank.msh
  - tank.vtu
report: tank.quality.json
