#include "quality/section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "geom/tet_measures.hpp"
#include "quality/quality_report.hpp"

namespace tetfront {
namespace {

// The in-plane axes (u, v) of a cut across `axis`.
std::array<int, 2> plane_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

// Where the plane crosses the segment a-b, given their signed distances (da >= 0 > db or the
// reverse), in the plane's axes.
std::array<double, 2> crossing(const Vec3& a, const Vec3& b, double da, double db, std::array<int, 2> uv) {
  const double t = da / (da - db);
  return {a[uv[0]] + t * (b[uv[0]] - a[uv[0]]), a[uv[1]] + t * (b[uv[1]] - a[uv[1]])};
}

// Counter-clockwise about the centroid (by angle; the polygons are convex).
void order_counter_clockwise(std::vector<std::array<double, 2>>& corners) {
  double cu = 0.0, cv = 0.0;
  for (const auto& c : corners) cu += c[0], cv += c[1];
  cu /= static_cast<double>(corners.size());
  cv /= static_cast<double>(corners.size());
  std::sort(corners.begin(), corners.end(), [&](const auto& a, const auto& b) {
    return std::atan2(a[1] - cv, a[0] - cu) < std::atan2(b[1] - cv, b[0] - cu);
  });
}

double polygon_area(const std::vector<std::array<double, 2>>& c) {
  double twice = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c[i];
    const auto& q = c[(i + 1) % c.size()];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * twice;
}

// RdYlBu: red (poor) through yellow to blue (regular).
std::string quality_colour(double rho) {
  static constexpr double stops[3][3] = {{215, 25, 28}, {255, 255, 191}, {44, 123, 182}};
  const double x = std::clamp(rho, 0.0, 1.0) * 2.0;
  const int k = x >= 1.0 ? 1 : 0;
  const double t = x - k;
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(stops[k][c] + t * (stops[k + 1][c] - stops[k][c])));
  return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

const char* palette(std::size_t k) {
  static const char* colours[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2",
                                  "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
  return colours[k % 10];
}

// 1, 2 or 5 x 10^k, about a fifth of `extent`.
double scale_bar_length(double extent) {
  const double target = extent / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * power <= target) return m * power;
  return power;
}

// The SVG document's start: size, white background, the title line.
std::string svg_start(double width, double height, double margin, const std::string& title) {
  std::string svg = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{:.0f}" height="{:.0f}" viewBox="0 0 {:.0f} {:.0f}">)", width,
      height, width, height);
  svg += "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += fmt::format(R"(<text x="{}" y="22" font-family="sans-serif" font-size="15">{}</text>)", margin, title);
  return svg + "\n";
}

// A legend entry: a colour swatch and its label at (x, y); returns the x of the next one.
double svg_swatch(std::string& svg, double x, double y, const char* colour, const std::string& label) {
  svg += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="12" height="12" fill="{}"/><text x="{:.1f}" y="{:.1f}" font-family="sans-serif" font-size="11">{}</text>)",
                     x, y, colour, x + 16, y + 10, xml_escaped(label));
  svg += "\n";
  return x + 24 + 6.5 * static_cast<double>(label.size());
}

// A scale bar ending at `right`, about a fifth of `extent` long, labelled with its length.
void svg_scale_bar(std::string& svg, double right, double y, double extent, double px) {
  const double bar = scale_bar_length(extent);
  svg += fmt::format(R"(<line x1="{:.2f}" y1="{:.1f}" x2="{:.2f}" y2="{:.1f}" stroke="black" stroke-width="2"/>)",
                     right - bar * px, y, right, y);
  svg += fmt::format(R"(<text x="{:.2f}" y="{:.1f}" font-family="sans-serif" font-size="11" text-anchor="middle">{:g}</text>)",
                     right - 0.5 * bar * px, y + 18, bar);
  svg += "\n";
}

}  // namespace

SectionPlane parse_section_plane(const std::string& text) {
  SectionPlane plane;
  const std::size_t equals = text.find('=');
  const std::string axis = text.substr(0, equals);
  const auto bad = [&] {
    return InputError(location_in("--plane " + text), "expected x=VALUE, y=VALUE or z=VALUE", "e.g. --plane z=-5");
  };
  if (equals == std::string::npos || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z') throw bad();
  plane.axis = axis[0] - 'x';
  try {
    std::size_t used = 0;
    plane.value = std::stod(text.substr(equals + 1), &used);
    if (used != text.size() - equals - 1 || !std::isfinite(plane.value)) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  return plane;
}

Section cut_mesh(const TetMesh& mesh, const SectionPlane& plane) {
  Section section;
  section.plane = plane;
  const std::array<int, 2> uv = plane_axes(plane.axis);
  // A vertex on the plane counts as above it (distance +0): every crossed edge then has one
  // end strictly below.
  const auto side = [&](const Vec3& p) { return p[plane.axis] - plane.value; };
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    double d[4];
    int below = 0;
    for (int i = 0; i < 4; ++i) below += (d[i] = side(c[i])) < 0.0;
    if (below == 0 || below == 4) continue;
    SectionPolygon polygon{t, {}};
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if ((d[i] < 0.0) != (d[j] < 0.0)) {
          const auto point = crossing(c[i], c[j], d[i], d[j], uv);
          // Edges from below to one vertex on the plane all cross there: one corner.
          if (std::find(polygon.corners.begin(), polygon.corners.end(), point) == polygon.corners.end())
            polygon.corners.push_back(point);
        }
    // A tet that only touches the plane with an edge or a vertex (from below) has no area there.
    if (polygon.corners.size() < 3) continue;
    order_counter_clockwise(polygon.corners);
    section.area += polygon_area(polygon.corners);
    section.polygons.push_back(std::move(polygon));
  }
  for (Index f = 0; f < mesh.boundary.size(); ++f) {
    const TriangleIds& tri = mesh.boundary[f];
    std::vector<std::array<double, 2>> ends;
    for (int i = 0; i < 3; ++i) {
      const Vec3& a = mesh.points[tri[i]];
      const Vec3& b = mesh.points[tri[(i + 1) % 3]];
      const double da = side(a), db = side(b);
      if ((da < 0.0) != (db < 0.0)) ends.push_back(crossing(a, b, da, db, uv));
    }
    if (ends.size() != 2) continue;
    section.boundary_traces.push_back({ends[0], ends[1]});
    section.trace_tags.push_back(f < mesh.boundary_tags.size() ? mesh.boundary_tags[f] : 0);
  }
  return section;
}

std::string section_svg(const TetMesh& mesh, const Section& section, SectionColour colour, double stretch,
                        const std::string& title) {
  constexpr double kMaxSide = 800.0, kMargin = 20.0, kHeader = 40.0, kFooter = 90.0;
  double lo_u = HUGE_VAL, lo_v = HUGE_VAL, hi_u = -HUGE_VAL, hi_v = -HUGE_VAL;
  for (const SectionPolygon& p : section.polygons)
    for (const auto& c : p.corners) {
      lo_u = std::min(lo_u, c[0]), hi_u = std::max(hi_u, c[0]);
      lo_v = std::min(lo_v, c[1] * stretch), hi_v = std::max(hi_v, c[1] * stretch);
    }
  const char* names[] = {"x", "y", "z"};
  const std::array<int, 2> uv = plane_axes(section.plane.axis);
  std::string svg;
  if (section.polygons.empty()) {
    lo_u = lo_v = 0.0, hi_u = hi_v = 1.0;
  }
  const double extent_u = std::max(hi_u - lo_u, 1e-300), extent_v = std::max(hi_v - lo_v, 1e-300);
  const double px = kMaxSide / std::max(extent_u, extent_v);  // pixels per unit (v already stretched)
  const double width = std::max(extent_u * px, 360.0) + 2 * kMargin, height = extent_v * px + kHeader + kFooter;
  const auto X = [&](double u) { return kMargin + (u - lo_u) * px; };
  const auto Y = [&](double v) { return kHeader + (hi_v - v * stretch) * px; };
  svg += svg_start(width, height, kMargin,
                   fmt::format("{}: cut at {} = {:.10g}, {} tets{}", xml_escaped(title), names[section.plane.axis],
                               section.plane.value, section.polygons.size(),
                               stretch != 1.0 ? fmt::format(", {} x {:g}", names[uv[1]], stretch) : ""));

  std::map<Tag, std::size_t> region_index;
  for (const SectionPolygon& p : section.polygons) region_index.emplace(mesh.tet_regions[p.tet], 0);
  std::size_t k = 0;
  for (auto& [tag, index] : region_index) index = k++;
  for (const SectionPolygon& p : section.polygons) {
    std::string points;
    for (const auto& c : p.corners) points += fmt::format("{}{:.2f},{:.2f}", points.empty() ? "" : " ", X(c[0]), Y(c[1]));
    const auto corners = mesh.corners(p.tet);
    const std::string fill = colour == SectionColour::Quality
                                 ? quality_colour(tet_radius_ratio(corners[0], corners[1], corners[2], corners[3]))
                                 : palette(region_index[mesh.tet_regions[p.tet]]);
    svg += fmt::format(R"(<polygon points="{}" fill="{}" stroke="#404040" stroke-width="0.3"/>)", points, fill);
    svg += "\n";
  }
  // Boundary traces: black, or in tag colours (after the regions') by boundary tag.
  std::map<Tag, std::size_t> boundary_index;
  if (colour == SectionColour::Tag)
    for (Tag tag : section.trace_tags) boundary_index.emplace(tag, 0);
  for (auto& [tag, index] : boundary_index) index = k++;
  for (std::size_t i = 0; i < section.boundary_traces.size(); ++i) {
    const auto& s = section.boundary_traces[i];
    const std::string stroke = colour == SectionColour::Tag ? palette(boundary_index[section.trace_tags[i]]) : "black";
    svg += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="{}"/>)",
                       X(s[0][0]), Y(s[0][1]), X(s[1][0]), Y(s[1][1]), stroke, colour == SectionColour::Tag ? 2.5 : 1.2);
    svg += "\n";
  }

  // Legend (colour bar or tags) and scale bar, under the picture.
  const double legend_y = height - kFooter + 20;
  if (colour == SectionColour::Quality) {
    for (int i = 0; i < 50; ++i)
      svg += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="4.2" height="12" fill="{}"/>)", kMargin + 4.0 * i, legend_y,
                         quality_colour((i + 0.5) / 50.0));
    for (double tick : {0.0, 0.5, 1.0})
      svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-family="sans-serif" font-size="11" text-anchor="middle">{:g}</text>)",
                         kMargin + 200.0 * tick, legend_y + 26, tick);
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-family="sans-serif" font-size="11">radius ratio</text>)",
                       kMargin + 208.0, legend_y + 10);
    svg += "\n";
  } else {
    double x = kMargin;
    const auto swatch = [&](const TagNames& names, Tag tag, std::size_t index, const char* kind) {
      const auto name = names.find(tag);
      x = svg_swatch(svg, x, legend_y, palette(index),
                     name != names.end() ? fmt::format("{} {}", kind, name->second) : fmt::format("{} {}", kind, tag));
    };
    for (const auto& [tag, index] : region_index) swatch(mesh.region_names, tag, index, "region");
    for (const auto& [tag, index] : boundary_index) swatch(mesh.boundary_names, tag, index, "boundary");
  }
  svg_scale_bar(svg, width - kMargin, legend_y + 40, extent_u, px);
  return svg + "</svg>\n";
}

std::string plan_svg(const TetMesh& mesh, const std::string& title, long hide_top_tag) {
  constexpr double kMaxSide = 800.0, kMargin = 20.0, kHeader = 40.0, kFooter = 80.0;
  std::vector<Index> faces;
  // Seen from above, a face whose outward normal points down is hidden behind the top; with a
  // tag hidden, what lies under it is drawn whichever way it faces.
  const auto faces_up = [&](Index f) {
    const TriangleIds& t = mesh.boundary[f];
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
  };
  for (Index f = 0; f < mesh.boundary.size(); ++f)
    if (hide_top_tag >= 0 ? mesh.boundary_tags[f] != static_cast<Tag>(hide_top_tag) : faces_up(f)) faces.push_back(f);
  double lo_x = HUGE_VAL, lo_y = HUGE_VAL, hi_x = -HUGE_VAL, hi_y = -HUGE_VAL;
  for (Index f : faces)
    for (Index v : mesh.boundary[f]) {
      const Vec3& p = mesh.points[v];
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
  if (faces.empty()) lo_x = lo_y = 0.0, hi_x = hi_y = 1.0;
  const double extent_x = std::max(hi_x - lo_x, 1e-300), extent_y = std::max(hi_y - lo_y, 1e-300);
  const double px = kMaxSide / std::max(extent_x, extent_y);
  const double width = std::max(extent_x * px, 360.0) + 2 * kMargin, height = extent_y * px + kHeader + kFooter;
  const auto X = [&](double x) { return kMargin + (x - lo_x) * px; };
  const auto Y = [&](double y) { return kHeader + (hi_y - y) * px; };
  // Painter's order: by the face's highest z, then by id (deterministic).
  const auto top_z = [&](Index f) {
    const TriangleIds& t = mesh.boundary[f];
    return std::max({mesh.points[t[0]].z, mesh.points[t[1]].z, mesh.points[t[2]].z});
  };
  std::sort(faces.begin(), faces.end(), [&](Index a, Index b) {
    const double za = top_z(a), zb = top_z(b);
    return za != zb ? za < zb : a < b;
  });
  std::map<Tag, std::size_t> tag_index;
  for (Tag t : mesh.boundary_tags) tag_index.emplace(t, 0);
  std::size_t k = 0;
  for (auto& [tag, index] : tag_index) index = k++;
  std::string svg =
      svg_start(width, height, kMargin, fmt::format("{}: plan view, {} boundary faces", xml_escaped(title), faces.size()));
  for (Index f : faces) {
    const TriangleIds& t = mesh.boundary[f];
    svg += fmt::format(R"(<polygon points="{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}" fill="{}" stroke="#303030" stroke-width="0.3"/>)",
                       X(mesh.points[t[0]].x), Y(mesh.points[t[0]].y), X(mesh.points[t[1]].x), Y(mesh.points[t[1]].y),
                       X(mesh.points[t[2]].x), Y(mesh.points[t[2]].y), palette(tag_index[mesh.boundary_tags[f]]));
    svg += "\n";
  }
  double x = kMargin;
  const double legend_y = height - kFooter + 20;
  for (const auto& [tag, index] : tag_index) {
    const auto name = mesh.boundary_names.find(tag);
    std::string label = name != mesh.boundary_names.end() ? name->second : fmt::format("tag {}", tag);
    if (hide_top_tag >= 0 && tag == static_cast<Tag>(hide_top_tag)) label += " (hidden)";
    x = svg_swatch(svg, x, legend_y, palette(index), label);
  }
  svg_scale_bar(svg, width - kMargin, legend_y + 34, extent_x, px);
  return svg + "</svg>\n";
}

}  // namespace tetfront
