// Figures of a surface for the stage report (issue 3, "The stage report"): facets per tag, edge
// lengths against the target spacing, the minimum triangle angle, the shells and the enclosed
// volume. Cost: O(T log T) (edges are made unique by sorting).
#pragma once

#include <cstddef>
#include <map>

#include "core/stage_report.hpp"
#include "surface/orient.hpp"

namespace tetfront {

struct SurfaceStats {
  std::size_t points = 0;
  std::size_t facets = 0;
  std::size_t edges = 0;
  std::map<Tag, std::size_t> facets_per_tag;
  double edge_min = 0.0, edge_mean = 0.0, edge_max = 0.0;  // length unit
  double min_angle_deg = 0.0;                              // smallest triangle angle
  double mean_min_angle_deg = 0.0;                         // mean over facets of their smallest
  // Fraction of edges with length in [target / 1.5, 1.5 target]; 0 when no target was given.
  double edges_within_factor_1_5 = 0.0;
};

// target_spacing: the spacing asked for (length unit), or 0 when there is none.
SurfaceStats surface_stats(const SurfaceMesh& surface, double target_spacing = 0.0);

// Adds the figures of an ordered surface to `report` (names listed in stats.cpp) and one note
// per shell ("shell 1: inner, depth 1, genus 0, 2340 facets, volume -0.2644").
void report_surface(const OrderedSurface& ordered, double target_spacing, StageReport& report);

}  // namespace tetfront
