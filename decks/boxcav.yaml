# The corpus box with two spherical cavities, as one STL holding three shells. STL has no
# groups, so every face gets the same tag; the ordering stage orients the inner shells.
tetfront: 1
name: boxcav

domain:
  surfaces:
    - {file: data/boxcav.stl, tag: walls}
  weld_tolerance: 1.0e-9   # relative to the bounding-box diagonal

sizing:
  default: 0.08            # the facets' edge length

# Repair works on every tet whose quality min(rho, sin of its smallest dihedral / sin 70.5 deg)
# is under target_quality (0.45 is about 25 deg); slivers are the tets under min_dihedral_deg.
repair: {min_dihedral_deg: 10, target_quality: 0.45, max_rounds: 6, insert_vertices: true}
output: [boxcav.msh, {file: boxcav.mesh, format: medit}]
