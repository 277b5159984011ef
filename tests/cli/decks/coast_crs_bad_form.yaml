# domain.coastal.crs is neither utm nor an authority code.
tetfront: 1
name: bad_form
domain:
  coastal:
    bathymetry: {file: ../../../decks/data/coast/zadar-coarse.tif, values: depth}
    outline: {shoreline: {}}
    min_depth: 4.0
    crs: UTM zone 33
sizing: {default: 1500.0}
