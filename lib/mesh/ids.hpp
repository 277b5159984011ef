// 32-bit ids for points, triangles and tets, with named sentinels (style.md section 2).
#pragma once

#include <cstdint>
#include <limits>

namespace tetfront {

using Index = std::uint32_t;
inline constexpr Index kNoIndex = std::numeric_limits<Index>::max();
inline constexpr Index kNoPoint = kNoIndex;
inline constexpr Index kNoTriangle = kNoIndex;
inline constexpr Index kNoTet = kNoIndex;

// A boundary or region tag as written to the files: always >= 1 (MFEM and Fluidity reject 0).
using Tag = std::int32_t;

}  // namespace tetfront
