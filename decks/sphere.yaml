# The unit sphere of the test corpus, given as a triangulated surface (binary STL, edges 0.05).
# Run: tetfront run decks/sphere.yaml --output-dir out/
tetfront: 1
name: sphere
units: m

domain:
  surfaces:
    - {file: data/sphere.stl, tag: wall}   # relative to this deck's directory

sizing:
  default: 0.05          # the facets' edge length; `from_surface` would interpolate them instead

output: [sphere.msh, sphere.vtu]         # .msh = MSH 2.2 ASCII; relative to --output-dir
