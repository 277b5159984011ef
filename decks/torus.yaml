# A torus (genus 1: the volume has a handle), R = 1, r = 0.35, from the test corpus.
tetfront: 1
name: torus

domain:
  surfaces:
    - {file: data/torus.stl, tag: wall}

sizing:
  default: 0.05          # the facets' edge length

smooth: {iterations: 20}
