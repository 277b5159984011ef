cmake_minimum_required(VERSION 3.25)
project(tetfront VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TETFRONT_WERROR "Treat warnings as errors" OFF)
option(TETFRONT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TETFRONT_BUILD_TESTS "Build the tests" ON)
option(TETFRONT_BUILD_BENCH "Build the micro-benchmarks (Google Benchmark)" ON)

include(cmake/warnings.cmake)

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# Libraries, bottom up: each one links only to those below it (style.md section 1).
# The order is the dependency order: a module may use only those listed before it.
set(TETFRONT_MODULES core geom mesh deck io quality plan surface coastal sizing seed front repair smooth pipeline)
foreach(module IN LISTS TETFRONT_MODULES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/lib/${module}/CMakeLists.txt)
    add_subdirectory(lib/${module})
  endif()
endforeach()
add_subdirectory(app)

if(TETFRONT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TETFRONT_BUILD_BENCH)
  add_subdirectory(tests/perf)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
