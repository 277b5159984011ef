tetfront_add_library(core SOURCES error.cpp json_writer.cpp hash.cpp mesh_format.cpp DEPS fmt::fmt)
