// Assertions at three levels, after Geogram's geo_assert / geo_debug_assert / geo_parano_assert
// (style.md section 5, kind 3: bugs). A failed assertion throws InternalError (exit code 4)
// whose message names the stage, the invariant, the source line and the ids involved, and asks
// for the deck:
//   TETFRONT_ASSERT(stage, cond, ids)           always on; for O(1) checks on rare paths
//   TETFRONT_DEBUG_ASSERT(stage, cond, ids)     on at level >= 1: builds without NDEBUG (Debug)
//   TETFRONT_PARANOID_ASSERT(stage, cond, ids)  on at level 2: the sanitizer build
//                                               (-DTETFRONT_SANITIZE=ON, .ci/run) sets it; for
//                                               checks that cost O(n) or more per call
// `stage` is the stage word ("front"), `ids` a string (fmt::format("face {}", f)) evaluated
// only when the condition fails. The level is TETFRONT_ASSERT_LEVEL (0, 1, 2), set by CMake
// (option TETFRONT_ASSERT_LEVEL) or else 1 without NDEBUG and 0 with it.
#pragma once

#include <string>

#include "core/error.hpp"

#ifndef TETFRONT_ASSERT_LEVEL
#ifdef NDEBUG
#define TETFRONT_ASSERT_LEVEL 0
#else
#define TETFRONT_ASSERT_LEVEL 1
#endif
#endif

namespace tetfront {

// Throws the InternalError of a failed assertion (never returns).
[[noreturn]] void assertion_failed(const char* stage, const char* condition, const char* file, int line,
                                   const std::string& ids);

}  // namespace tetfront

#define TETFRONT_ASSERT(stage, cond, ids)                                          \
  do {                                                                             \
    if (!(cond)) ::tetfront::assertion_failed(stage, #cond, __FILE__, __LINE__, (ids)); \
  } while (false)

#define TETFRONT_DEBUG_ASSERT(stage, cond, ids)           \
  do {                                                    \
    if constexpr (TETFRONT_ASSERT_LEVEL >= 1) TETFRONT_ASSERT(stage, cond, ids); \
  } while (false)

#define TETFRONT_PARANOID_ASSERT(stage, cond, ids)        \
  do {                                                    \
    if constexpr (TETFRONT_ASSERT_LEVEL >= 2) TETFRONT_ASSERT(stage, cond, ids); \
  } while (false)
