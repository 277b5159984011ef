# One interface target carries the project's warning and sanitizer flags; every target links it.
add_library(tetfront_warnings INTERFACE)
target_compile_options(tetfront_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TETFRONT_WERROR)
  target_compile_options(tetfront_warnings INTERFACE -Werror)
endif()
if(TETFRONT_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets add -fsanitize=fuzzer at link.
  target_compile_options(tetfront_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=all)
  target_link_options(tetfront_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(TETFRONT_SANITIZE)
  target_compile_options(tetfront_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tetfront_warnings INTERFACE -fsanitize=address,undefined)
endif()
# Assertion level of core/assert.hpp: 0 cheap checks only, 1 + debug checks, 2 + paranoid
# checks. Default: 2 in the sanitizer build (CI), else 1 without NDEBUG and 0 with it.
if(TETFRONT_SANITIZE)
  set(_tetfront_assert_default 2)
else()
  set(_tetfront_assert_default "")
endif()
set(TETFRONT_ASSERT_LEVEL "${_tetfront_assert_default}" CACHE STRING "core/assert.hpp level (0, 1, 2; empty = from NDEBUG)")
if(NOT TETFRONT_ASSERT_LEVEL STREQUAL "")
  target_compile_definitions(tetfront_warnings INTERFACE TETFRONT_ASSERT_LEVEL=${TETFRONT_ASSERT_LEVEL})
endif()

# tetfront_add_library(NAME SOURCES... DEPS ...): lib/NAME as target tetfront_NAME.
function(tetfront_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tetfront_${name} STATIC ${ARG_SOURCES})
  target_include_directories(tetfront_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(tetfront_${name} PUBLIC ${ARG_DEPS} PRIVATE tetfront_warnings ${ARG_PRIVATE_DEPS})
endfunction()
