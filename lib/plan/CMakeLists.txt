tetfront_add_library(plan
  SOURCES arrange.cpp discretize.cpp mesh_plan.cpp plan_quality.cpp validate_plan.cpp narrow_passages.cpp
          detail/segment_contacts.cpp detail/advancing_front_2d.cpp detail/improve_2d.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh)
