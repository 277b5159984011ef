// Synthetic bathymetry for the coastal pipeline tests: an ESRI ASCII grid of `ncols` x `nrows`
// cells of side `cell` from (0, 0), whose depth (positive down; NODATA_value -9999 = land)
// depends on x alone, given at the cell centres by depth_at(x).
#pragma once

#include <filesystem>
#include <fstream>

namespace tetfront::pipeline_test {

template <class DepthAt>
void write_depth_profile_grid(const std::filesystem::path& file, int ncols, int nrows, double cell, DepthAt depth_at) {
  std::ofstream grid(file);
  grid << "ncols " << ncols << "\nnrows " << nrows << "\nxllcorner 0\nyllcorner 0\ncellsize " << cell
       << "\nNODATA_value -9999\n";
  for (int row = 0; row < nrows; ++row)
    for (int i = 0; i < ncols; ++i) grid << depth_at((i + 0.5) * cell) << (i + 1 < ncols ? " " : "\n");
}

}  // namespace tetfront::pipeline_test
