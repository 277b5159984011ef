tetfront_add_library(pipeline
  SOURCES run.cpp stages.cpp outputs.cpp commands.cpp
  DEPS tetfront_core tetfront_deck tetfront_io tetfront_quality tetfront_surface tetfront_sizing tetfront_seed
       tetfront_front spdlog::spdlog)
