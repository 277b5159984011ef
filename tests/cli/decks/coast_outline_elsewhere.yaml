# A lon/lat grid projected to UTM with an outline in local metres without a CRS (taken as in
# UTM): the two do not overlap, and the error names both files and their CRSs.
tetfront: 1
name: elsewhere
domain:
  coastal:
    bathymetry: {file: ../../../decks/data/coast/zadar-coarse.tif, values: depth}
    outline: {file: coastal/outline.csv}
    min_depth: 4.0
    crs: utm
sizing: {default: 1500.0}
