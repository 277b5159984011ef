tetfront_add_test(coastal bathymetry.cpp xyz.cpp outline.cpp shoreline.cpp arrange_inputs.cpp border_corners.cpp crs.cpp
                  build_coastal.cpp seabed.cpp)
# The tests write their GeoTIFF / NetCDF / GeoJSON inputs through GDAL's C API.
find_package(GDAL REQUIRED)
target_link_libraries(test_coastal PRIVATE GDAL::GDAL fmt::fmt tetfront_geom tetfront_surface)
# The hand-off to the plan mesher is checked once lib/plan is built.
if(TARGET tetfront_plan)
  target_link_libraries(test_coastal PRIVATE tetfront_plan)
  target_compile_definitions(test_coastal PRIVATE TETFRONT_HAVE_PLAN=1)
endif()
