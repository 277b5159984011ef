#include "quality/quality_report.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace tetfront {

std::string format_quality_table(const QualityStats& s) {
  std::string out;
  out += fmt::format("  tets {}   points {}   volume {:.9g}\n", s.tet_count, s.point_count, s.volume);
  out += fmt::format("  radius ratio (3 r_in / R_circ, 1 = regular): mean {:.4f}  min {:.4f}  p1 {:.4f}  geometric mean {:.4f}\n",
                     s.rho_mean, s.rho_min, s.rho_p1, s.rho_geometric_mean);
  out += fmt::format("  dihedral angle: min {:.2f} deg  max {:.2f} deg\n", s.dihedral_min_deg, s.dihedral_max_deg);
  out += fmt::format("  edge length: min {:.6g}  mean {:.6g}  max {:.6g}\n", s.edge_min, s.edge_mean, s.edge_max);
  out += fmt::format("  rho < {}: {}   slivers (dihedral < {} or > {} deg): {}\n", s.options.poor_radius_ratio,
                     s.poor_count, s.options.sliver_min_dihedral_deg, 180.0 - s.options.sliver_min_dihedral_deg,
                     s.sliver_count);
  const std::size_t peak = s.histogram.empty() ? 0 : *std::max_element(s.histogram.begin(), s.histogram.end());
  const double width = s.histogram.empty() ? 1.0 : 1.0 / static_cast<double>(s.histogram.size());
  for (std::size_t b = 0; b < s.histogram.size(); ++b) {
    const std::size_t bar = peak == 0 ? 0 : (s.histogram[b] * 40 + peak - 1) / peak;
    out += fmt::format("  {:.2f}-{:.2f} {:>9} {}\n", static_cast<double>(b) * width,
                       static_cast<double>(b + 1) * width, s.histogram[b], std::string(bar, '#'));
  }
  return out;
}

void write_quality_json(JsonWriter& json, const QualityStats& s) {
  json.begin_object();
  json.field("tets", static_cast<std::uint64_t>(s.tet_count));
  json.field("points", static_cast<std::uint64_t>(s.point_count));
  json.field("volume", s.volume);
  json.key("radius_ratio").begin_object();
  json.field("definition", "3 r_in / R_circ, 1 for the regular tetrahedron");
  json.field("mean", s.rho_mean);
  json.field("min", s.rho_min);
  json.field("p1", s.rho_p1);
  json.field("geometric_mean", s.rho_geometric_mean);
  json.field("worst_tet", static_cast<std::uint64_t>(s.worst_tet));
  json.end_object();
  json.key("dihedral_deg").begin_object();
  json.field("min", s.dihedral_min_deg);
  json.field("max", s.dihedral_max_deg);
  json.end_object();
  json.key("edge_length").begin_object();
  json.field("min", s.edge_min);
  json.field("mean", s.edge_mean);
  json.field("max", s.edge_max);
  json.end_object();
  json.field("poor_threshold", s.options.poor_radius_ratio);
  json.field("poor", static_cast<std::uint64_t>(s.poor_count));
  json.field("sliver_threshold_deg", s.options.sliver_min_dihedral_deg);
  json.field("slivers", static_cast<std::uint64_t>(s.sliver_count));
  json.key("histogram").begin_object();
  json.field("bin_width", s.histogram.empty() ? 0.0 : 1.0 / static_cast<double>(s.histogram.size()));
  json.key("counts").begin_array();
  for (std::size_t count : s.histogram) json.value(static_cast<std::uint64_t>(count));
  json.end_array();
  json.end_object();
  json.end_object();
}

std::string quality_json(const QualityStats& stats) {
  JsonWriter json;
  write_quality_json(json, stats);
  return json.str();
}

namespace {

std::size_t histogram_peak(const QualityStats& s) {
  return s.histogram.empty() ? 0 : *std::max_element(s.histogram.begin(), s.histogram.end());
}

}  // namespace

std::string xml_escaped(const std::string& text) {
  std::string escaped;
  for (char ch : text) {
    if (ch == '<') escaped += "&lt;";
    else if (ch == '>') escaped += "&gt;";
    else if (ch == '&') escaped += "&amp;";
    else escaped += ch;
  }
  return escaped;
}

std::string quality_svg(const QualityStats& s, const std::string& title, const QualityStats* before,
                        const std::string& before_title) {
  constexpr double kWidth = 840, kHeight = 360, kLeft = 60, kRight = 20, kBottom = 50;
  const double top = before ? 70 : 50;  // room for the legend's second line
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - top - kBottom;
  const std::size_t bins = std::max<std::size_t>(1, s.histogram.size());
  const std::size_t peak = std::max(histogram_peak(s), before ? histogram_peak(*before) : 0);
  const double bar_w = plot_w / static_cast<double>(bins);
  std::string svg;
  svg += fmt::format(R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}">)svg", kWidth,
                     kHeight, kWidth, kHeight);
  svg += "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const auto legend = [&](double y, const std::string& name, const QualityStats& q, const char* fill, const char* stroke) {
    svg += fmt::format(R"svg(<rect x="{}" y="{}" width="12" height="12" fill="{}" stroke="{}"/>)svg", kLeft, y - 11, fill,
                       stroke);
    svg += fmt::format(
        R"svg(<text x="{}" y="{}" font-family="sans-serif" font-size="14">{}: {} tets, mean rho {:.3f}, min {:.3f}, min dihedral {:.1f} deg, {} slivers</text>)svg",
        kLeft + 18, y, xml_escaped(name), q.tet_count, q.rho_mean, q.rho_min, q.dihedral_min_deg, q.sliver_count);
    svg += "\n";
  };
  // Bars of the mesh, then the outlines of the one before on top, so that both stay visible.
  const auto bars = [&](const QualityStats& q, const char* style) {
    for (std::size_t b = 0; b < q.histogram.size() && b < bins; ++b) {
      const double h = peak == 0 ? 0.0 : plot_h * static_cast<double>(q.histogram[b]) / static_cast<double>(peak);
      svg += fmt::format(R"svg(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" {}><title>{}</title></rect>)svg",
                         kLeft + bar_w * static_cast<double>(b) + 1, top + plot_h - h, bar_w - 2, h, style, q.histogram[b]);
      svg += "\n";
    }
  };
  legend(22, title, s, "#3b7dd8", "#3b7dd8");
  bars(s, R"svg(fill="#3b7dd8")svg");
  if (before) {
    legend(44, before_title, *before, "white", "#606060");
    bars(*before, R"svg(fill="none" stroke="#606060" stroke-width="1.5")svg");
  }
  svg += fmt::format(R"svg(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="black"/>)svg", kLeft, top + plot_h, kLeft + plot_w,
                     top + plot_h);
  svg += "\n";
  for (int tick = 0; tick <= 10; tick += 2) {
    const double x = kLeft + plot_w * tick / 10.0;
    svg += fmt::format(R"svg(<text x="{:.1f}" y="{}" font-family="sans-serif" font-size="12" text-anchor="middle">{:.1f}</text>)svg",
                       x, top + plot_h + 18, tick / 10.0);
    svg += "\n";
  }
  svg += fmt::format(
      R"svg(<text x="{}" y="{}" font-family="sans-serif" font-size="12" text-anchor="middle">radius ratio 3 r_in / R_circ (1 = regular)</text>)svg",
      kLeft + plot_w / 2, kHeight - 10);
  svg += fmt::format(R"svg(<text x="14" y="{}" font-family="sans-serif" font-size="12" transform="rotate(-90 14 {})" text-anchor="middle">tets (peak {})</text>)svg",
                     top + plot_h / 2, top + plot_h / 2, peak);
  svg += "\n</svg>\n";
  return svg;
}

}  // namespace tetfront
