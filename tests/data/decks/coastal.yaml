# A complete coastal deck, for the deck parser's tests (its files are placeholders).
tetfront: 1
name: harbour
units: m
domain:
  coastal:
    bathymetry:
      file: files/depth.asc
      values: elevation
    outline:
      file: files/outline.csv
    free_surface: 0.5
    min_depth: 2.0
    tags: {top: surface, bottom: bed}
  vertical_scale: 4.0
sizing:
  default: 25.0
  min: 2.0
  max: 100.0
  clustering:
    - at: [1200.0, 450.0, -3.0]
      courant: {C: 0.9, dt: 2.0, g: 9.81}
    - at: [300.0, 800.0, -1.0]
      spacing: 5.0
  interpolation: {power: 3, points: 6}
  refine:
    - box: [[1000, 400, -10], [1400, 500, 0]]
      spacing: 4.0
    - sphere: {center: [0, 0, -1], radius: 50}
      spacing: 3.0
seeding: {interval: 2.0, coarse_interval: 20.0, boundary_clearance: 0.25}
front: {max_candidates: 64, max_deferrals: 5, defer_below_quality: 0.1, regeneration_attempts: 4, allow_steiner: false}
repair: {enabled: false, min_dihedral_deg: 12.5}
smooth: {iterations: 30}
output:
  - harbour.msh
  - {file: harbour_v4.msh, format: msh4}
  - harbour.node
report: false
seed: 18446744073709551615
