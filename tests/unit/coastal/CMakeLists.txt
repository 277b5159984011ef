tetfront_add_test(coastal bathymetry.cpp xyz.cpp outline.cpp shoreline.cpp build_coastal.cpp)
# The tests write their GeoTIFF / NetCDF / GeoJSON inputs through GDAL's C API.
find_package(GDAL REQUIRED)
target_link_libraries(test_coastal PRIVATE GDAL::GDAL fmt::fmt tetfront_geom tetfront_surface)
