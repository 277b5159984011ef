#include "coastal/detail/gdal_loader.hpp"

#include <dlfcn.h>

#include <string>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleName = "libtetfront_gdal.so";

// The loaded module, opened once per process: a cache of a read-only library, not state that
// changes any result.
void* module_handle() {
  static void* const handle = [] {
    std::string tried;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    for (const fs::path& candidate : {ec ? fs::path() : exe.parent_path() / kModuleName, fs::path(TETFRONT_GDAL_MODULE)}) {
      if (candidate.empty()) continue;
      if (void* h = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
      tried += fmt::format("\n  {}: {}", candidate.string(), dlerror());
    }
    throw InternalError(fmt::format("cannot load tetfront's GDAL reader module, needed for this file format:{}", tried));
  }();
  return handle;
}

template <typename Function>
Function entry(const char* name) {
  void* symbol = dlsym(module_handle(), name);
  if (!symbol) throw InternalError(fmt::format("tetfront's GDAL reader module has no entry point {}", name));
  return reinterpret_cast<Function>(symbol);
}

}  // namespace

Bathymetry read_raster_with_gdal(const fs::path& file) {
  using ReadRaster = void (*)(const fs::path*, Bathymetry*);
  Bathymetry grid;
  entry<ReadRaster>("tetfront_gdal_read_raster")(&file, &grid);
  return grid;
}

Outline read_outline_with_gdal(const fs::path& file, std::string_view default_tag) {
  using ReadOutline = void (*)(const fs::path*, const std::string_view*, Outline*);
  Outline outline;
  entry<ReadOutline>("tetfront_gdal_read_outline")(&file, &default_tag, &outline);
  return outline;
}

std::optional<Crs> crs_with_gdal(const std::string& text, std::string& error) {
  using FromText = bool (*)(const std::string*, Crs*, std::string*);
  Crs crs;
  if (!entry<FromText>("tetfront_gdal_crs_from_text")(&text, &crs, &error)) return std::nullopt;
  return crs;
}

bool same_crs_with_gdal(const std::string& wkt_a, const std::string& wkt_b) {
  using Same = bool (*)(const std::string*, const std::string*);
  return entry<Same>("tetfront_gdal_same_crs")(&wkt_a, &wkt_b);
}

std::optional<std::size_t> transform_with_gdal(const std::string& from_wkt, const std::string& to_wkt,
                                               std::vector<plan::Vec2>& points, std::string& error) {
  using Transform = bool (*)(const std::string*, const std::string*, std::vector<plan::Vec2>*, std::size_t*, std::string*);
  std::size_t failed = 0;
  if (entry<Transform>("tetfront_gdal_transform_points")(&from_wkt, &to_wkt, &points, &failed, &error)) return std::nullopt;
  return failed;
}

}  // namespace tetfront::coastal::detail
