tetfront_add_library(quality
  SOURCES quality_stats.cpp quality_report.cpp skewness.cpp validate.cpp compare.cpp section.cpp detail/overlap_check.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh tetfront_sizing)
