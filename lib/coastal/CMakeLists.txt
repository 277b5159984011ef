# Coastal inputs: bathymetry grids (GDAL rasters, XYZ soundings), plan-view outlines (CSV, any
# OGR vector) and shoreline contours, and the coastal surface builder.
#
# GDAL is not linked into the program: its readers live in a module, libtetfront_gdal.so, that
# the program loads on first use (detail/gdal_loader.hpp), so that runs that read no GDAL format
# do not pay for GDAL's ~120 shared libraries. The module sits beside the tetfront executable;
# programs linking tetfront_coastal export their symbols (-rdynamic) for it.
find_package(GDAL REQUIRED)

add_library(tetfront_gdal MODULE detail/gdal_module.cpp detail/gdal_raster.cpp detail/ogr_outline.cpp detail/gdal_crs.cpp)
set_target_properties(tetfront_gdal PROPERTIES POSITION_INDEPENDENT_CODE ON
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
target_include_directories(tetfront_gdal PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(tetfront_gdal PRIVATE GDAL::GDAL fmt::fmt tetfront_warnings)

set(TETFRONT_COASTAL_DEPS tetfront_core tetfront_geom tetfront_mesh)
if(TARGET tetfront_plan)
  list(APPEND TETFRONT_COASTAL_DEPS tetfront_plan)
endif()
tetfront_add_library(coastal
  SOURCES
    bathymetry.cpp
    crs.cpp
    georeference.cpp
    read_outline.cpp
    shoreline.cpp
    detail/gdal_loader.cpp
    detail/esri_ascii.cpp
    detail/xyz_soundings.cpp
    detail/text_fields.cpp
    detail/csv_outline.cpp
    detail/marching_squares.cpp
    detail/simplify_rings.cpp
    detail/border_corners.cpp
    detail/project_grid.cpp
    seabed.cpp
    build_coastal.cpp
  DEPS ${TETFRONT_COASTAL_DEPS}
  PRIVATE_DEPS fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(tetfront_coastal PRIVATE TETFRONT_GDAL_MODULE="$<TARGET_FILE:tetfront_gdal>")
target_link_options(tetfront_coastal INTERFACE -rdynamic)
add_dependencies(tetfront_coastal tetfront_gdal)
