# domain.coastal.crs names a geographic CRS: the mesh needs a projected one.
tetfront: 1
name: geographic
domain:
  coastal:
    bathymetry: {file: ../../../decks/data/coast/zadar-coarse.tif, values: depth}
    outline: {shoreline: {}}
    min_depth: 4.0
    crs: EPSG:4326
sizing: {default: 1500.0}
