tetfront_add_library(front
  SOURCES front.cpp detail/front_state.cpp detail/advance.cpp detail/closure.cpp detail/chebyshev.cpp detail/assemble.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh fmt::fmt
  PRIVATE_DEPS spdlog::spdlog)
# detail/plane_side.hpp's static filter bound assumes every product and sum is rounded on its
# own: no fused multiply-add.
target_compile_options(tetfront_front PRIVATE -ffp-contract=off)
