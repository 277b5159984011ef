# The corpus coastal basin (1000 m x 600 m, 2 m deep at the shore x = 0, 20 m at x = 1000, a
# trench at x = 500), given as a closed STL. STL has no groups, so one tag covers every face;
# the coastal domain (bathymetry + outline) will tag free surface, seabed and walls apart.
tetfront: 1
name: basin
units: m
seed: 1

domain:
  surfaces:
    - {file: data/basin.stl, tag: boundary}

sizing:
  default: 10.0            # the facets' edge length, in metres
  min: 4.0
  max: 20.0
  clustering:
    # Near the shore: spacing from the Courant condition, sqrt(g h) dt / C = sqrt(9.81 * 3) * 1 / 0.9
    # = 6.0 m. h is given because a surfaces domain has no bathymetry to read it from.
    - at: [50.0, 300.0, -1.5]
      courant: {C: 0.9, dt: 1.0, h: 3.0}
  interpolation: {power: 2, points: 4}

output:
  - basin.msh
  - basin.vtu
report: basin.quality.json
