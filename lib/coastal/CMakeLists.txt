# Coastal inputs: bathymetry grids (GDAL rasters, XYZ soundings), plan-view outlines (CSV, any
# OGR vector) and shoreline contours. GDAL stays private: no public header includes it.
find_package(GDAL REQUIRED)
set(TETFRONT_COASTAL_DEPS tetfront_core tetfront_geom tetfront_mesh)
if(TARGET tetfront_plan)
  list(APPEND TETFRONT_COASTAL_DEPS tetfront_plan)
endif()
tetfront_add_library(coastal
  SOURCES
    bathymetry.cpp
    read_outline.cpp
    shoreline.cpp
    detail/gdal_raster.cpp
    detail/esri_ascii.cpp
    detail/xyz_soundings.cpp
    detail/text_fields.cpp
    detail/csv_outline.cpp
    detail/ogr_outline.cpp
    detail/marching_squares.cpp
    detail/simplify_rings.cpp
    build_coastal.cpp
  DEPS ${TETFRONT_COASTAL_DEPS}
  PRIVATE_DEPS fmt::fmt GDAL::GDAL)
