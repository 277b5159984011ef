# A small harbour from a grid and a tagged outline: the CLI meshes it twice and checks it.
tetfront: 1
name: harbour
domain:
  coastal:
    bathymetry: {file: coastal/harbour.asc, values: depth}
    outline: {file: coastal/outline.csv}
    min_depth: 1.0
  vertical_scale: 4
sizing: {default: 40.0}
output: [harbour.msh, harbour.vtu, harbour.mesh]
