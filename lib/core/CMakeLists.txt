tetfront_add_library(core SOURCES error.cpp DEPS fmt::fmt)
