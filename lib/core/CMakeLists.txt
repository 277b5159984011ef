tetfront_add_library(core SOURCES error.cpp json_writer.cpp hash.cpp DEPS fmt::fmt)
