tetfront_add_library(front
  SOURCES front.cpp detail/front_state.cpp detail/advance.cpp detail/closure.cpp detail/assemble.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh fmt::fmt)
