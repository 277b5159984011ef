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

}  // namespace tetfront::coastal::detail
