# A torus (genus 1: the volume has a handle), R = 1, r = 0.35, from the test corpus.
tetfront: 1
name: torus

domain:
  surfaces:
    - {file: data/torus.stl, tag: wall}

sizing:
  default: 0.05          # the facets' edge length

# The paper's Laplacian smoothing (each free node to the centre of its surrounding polyhedron,
# kept only where no tet inverts and the star's worst does not drop); the default is `optimize`.
smooth: {method: laplacian, iterations: 20, tolerance: 0.001, flip_below_quality: 0.7}
