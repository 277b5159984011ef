// The quality report in the three forms a user reads it: a short table for the log, JSON for
// scripts and golden regression, an SVG histogram of rho for a browser.
#pragma once

#include <string>

#include "core/json_writer.hpp"
#include "quality/quality_stats.hpp"

namespace tetfront {

// A few lines: counts, rho mean/min/p1/geometric mean, dihedral range, poor and sliver counts,
// and the histogram as a bar chart in text.
std::string format_quality_table(const QualityStats& stats);

// Appends the statistics as one JSON object (the caller may embed it in a larger document).
void write_quality_json(JsonWriter& json, const QualityStats& stats);

// A standalone JSON document of the statistics.
std::string quality_json(const QualityStats& stats);

// `text` with <, > and & as XML entities, for SVG text.
std::string xml_escaped(const std::string& text);

// A standalone SVG document: the histogram of rho, with the mean and the sliver count in the title.
// With `before` (e.g. the front's raw mesh, from --dump-stages), its histogram is drawn as grey
// outlines behind, on the same scale, and a legend gives both meshes' mean rho, minimum
// dihedral angle and slivers: what repair and smoothing changed, at a glance.
std::string quality_svg(const QualityStats& stats, const std::string& title, const QualityStats* before = nullptr,
                        const std::string& before_title = "");

}  // namespace tetfront
