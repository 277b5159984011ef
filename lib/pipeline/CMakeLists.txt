tetfront_add_library(pipeline
  SOURCES run.cpp batch.cpp stages.cpp improve_stages.cpp stage_options.cpp meshing_space.cpp coastal_stage.cpp seabed_remesh.cpp sizing_inputs.cpp outputs.cpp surface_files.cpp estimate.cpp commands.cpp refine_command.cpp refine_stage.cpp boundary_projectors.cpp vertical_scale.cpp
  DEPS tetfront_core tetfront_deck tetfront_io tetfront_quality tetfront_surface tetfront_plan tetfront_coastal tetfront_sizing tetfront_seed
       tetfront_front tetfront_refine tetfront_repair tetfront_smooth spdlog::spdlog)
