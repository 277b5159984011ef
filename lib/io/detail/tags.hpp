// Tag normalisation shared by the readers: every tag a reader returns is >= 1.
#pragma once

#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront::io_detail {

// Makes every tag >= 1 (MFEM and Fluidity reject 0). Tags that are already positive keep their
// value. Each distinct tag <= 0 (0 is "no tag" in every format we read) gets a new id
// max(positive tags) + 1, + 2, ... in increasing order of its old value, so a file without any
// tags comes out all 1. Names follow their tags; names of unused non-positive tags are dropped.
void normalize_tags(std::vector<Tag>& tags, TagNames& names);

}  // namespace tetfront::io_detail
