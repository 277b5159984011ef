# Local remeshing: the tank of decks/tank-remesh.yaml (96 CAD slivers), with only the facets of
# its top cap remeshed, as one would refine the surface around an inlet and leave the rest of
# a given triangulation as it is. `within` is a box; the facets whose centroid lies in it are
# remeshed at the deck's spacing, every other facet is kept bit for bit.
tetfront: 1
name: tank-local
units: m
seed: 1

domain:
  surfaces:
    - {file: data/tank.stl, tag: wall}
  remesh:
    within: [[-1.5, -1.5, 1.4], [1.5, 1.5, 1.6]]

sizing:
  default: 0.1

output:
  - tank-local.msh
report: tank-local.quality.json
