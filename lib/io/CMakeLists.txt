tetfront_add_library(io
  SOURCES
    atomic_file.cpp
    detail/text_cursor.cpp
    detail/tags.cpp
    read_surface.cpp
    read_stl.cpp
    read_obj.cpp
    read_off.cpp
    read_ply.cpp
    read_medit.cpp
    read_msh.cpp
    read_vtu.cpp
    read_tetgen.cpp
    read_mesh.cpp
    write_mesh.cpp
    write_msh.cpp
    write_vtu.cpp
    write_medit.cpp
    write_tetgen.cpp
  DEPS tetfront_core tetfront_mesh tetfront_geom fmt::fmt
  PRIVATE_DEPS spdlog::spdlog)
