# A lon/lat GeoTIFF (EPSG:4326) without domain.coastal.crs: degrees are not lengths.
tetfront: 1
name: lonlat
domain:
  coastal:
    bathymetry: {file: ../../../decks/data/coast/zadar-coarse.tif, values: depth}
    outline: {shoreline: {}}
    min_depth: 4.0
sizing: {default: 1500.0}
