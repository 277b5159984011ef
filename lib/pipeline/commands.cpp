#include "pipeline/commands.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "core/hash.hpp"
#include "deck/deck.hpp"
#include "io/atomic_file.hpp"
#include "io/read_mesh.hpp"
#include "io/read_surface.hpp"
#include "io/write_mesh.hpp"
#include "pipeline/coastal_stage.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/stages.hpp"
#include "quality/quality_report.hpp"
#include "quality/section.hpp"
#include "quality/skewness.hpp"
#include "quality/validate.hpp"

namespace tetfront {

namespace fs = std::filesystem;

TetMesh read_mesh_with_tets(const fs::path& mesh_file) {
  TetMesh mesh = read_tet_mesh(mesh_file);
  if (mesh.tets.empty())
    throw InputError(location_in(mesh_file.string()),
                     fmt::format("the mesh has no tets ({} points, {} boundary faces)", mesh.points.size(),
                                 mesh.boundary.size()),
                     "a tet mesh is needed");
  return mesh;
}

std::string validate_deck_file(const fs::path& deck_file, const fs::path& output_dir,
                               const std::vector<deck::DeckOverride>& overrides) {
  const deck::Deck deck = deck::load_deck(deck_file, overrides);
  if (const auto* surfaces = std::get_if<std::vector<deck::SurfaceSpec>>(&deck.domain.source))
    for (const deck::SurfaceSpec& spec : *surfaces) read_surface(spec.file);
  // A named CRS is checked as run checks it (utm needs the files: run places it).
  if (const auto* coastal = std::get_if<deck::CoastalOptions>(&deck.domain.source); coastal && coastal->crs && *coastal->crs != "utm")
    coastal::named_target_crs(stages::crs_request(deck));
  check_output_targets(deck, output_dir, true);
  stages::check_refine_for_run(deck);
  std::string text = deck::describe_deck(deck);
  for (const std::string& warning : deck::deck_warnings(deck)) text += "\nwarning: " + warning;
  return text;
}

void remove_temporaries_on_signals_for_program() { remove_temporaries_on_signals(); }

CheckOutcome check_mesh_file(const fs::path& mesh_file, const fs::path& surface_file, bool check_overlaps,
                             double match_tolerance_rel) {
  const TetMesh mesh = read_tet_mesh(mesh_file);
  std::optional<SurfaceMesh> surface;
  if (!surface_file.empty()) surface = read_surface(surface_file);
  ValidateOptions options;
  options.check_overlaps = check_overlaps;
  options.surface_match_tolerance_rel = match_tolerance_rel;
  const ValidationReport report = validate_mesh(mesh, surface ? &*surface : nullptr, options);
  CheckOutcome outcome;
  outcome.valid = report.valid();
  outcome.text = fmt::format("{}: {} points, {} tets, {} boundary faces, {} interior faces\n", mesh_file.string(),
                             mesh.points.size(), mesh.tets.size(), report.boundary_faces, report.interior_faces);
  outcome.text += fmt::format("  tet volume {:.12g}, enclosed by the boundary {:.12g}\n", report.tet_volume,
                              report.boundary_volume);
  if (surface) outcome.text += fmt::format("  boundary compared with {} ({} facets)\n", surface_file.string(), surface->size());
  if (report.overlaps_checked)
    outcome.text += fmt::format("  overlap test on {} tet pairs\n", report.overlap_pairs_tested);
  outcome.text += report.valid() ? fmt::format("valid ({:.3f} s)\n", report.seconds)
                                 : fmt::format("INVALID: {} defects\n{}", report.defect_count(), report.summary());
  return outcome;
}

std::string quality_of_mesh_file(const fs::path& mesh_file, const fs::path& json_file, const fs::path& svg_file,
                                 const fs::path& before_file) {
  const TetMesh mesh = read_mesh_with_tets(mesh_file);
  const QualityStats stats = compute_quality(mesh);
  std::string text = fmt::format("{}:\n{}  OpenFOAM face skewness: {}\n", mesh_file.string(), format_quality_table(stats),
                                 skewness_summary(face_skewness(mesh)));
  std::optional<QualityStats> before;
  if (!before_file.empty()) {
    before = compute_quality(read_mesh_with_tets(before_file));
    text += fmt::format("before: {}:\n{}", before_file.string(), format_quality_table(*before));
  }
  if (!json_file.empty()) {
    write_file_atomically(json_file, quality_json(stats));
    text += fmt::format("wrote {}\n", json_file.string());
  }
  if (!svg_file.empty()) {
    write_file_atomically(svg_file, quality_svg(stats, mesh_file.filename().string(), before ? &*before : nullptr,
                                          before_file.filename().string()));
    text += fmt::format("wrote {}\n", svg_file.string());
  }
  return text;
}

CompareOutcome compare_mesh_files(const fs::path& mesh_file, const fs::path& golden_file,
                                  const CompareTolerances& tolerances, bool exact) {
  if (exact) {
    const std::string a = read_file_content(mesh_file), b = read_file_content(golden_file);
    const auto at = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
    if (at.first == a.end() && at.second == b.end())
      return {true, fmt::format("identical: {} bytes\n", a.size())};
    const auto offset = static_cast<std::size_t>(at.first - a.begin());
    std::size_t line = 1 + static_cast<std::size_t>(std::count(a.begin(), at.first, '\n'));
    return {false, fmt::format("DIFFERENT: {} ({} bytes) and {} ({} bytes) differ first at byte {} (line {})\n",
                               mesh_file.string(), a.size(), golden_file.string(), b.size(), offset, line)};
  }
  const Comparison comparison =
      compare_meshes(read_mesh_with_tets(mesh_file), read_mesh_with_tets(golden_file), tolerances);
  return {comparison.same(),
          fmt::format("{} against {}:\n{}", mesh_file.string(), golden_file.string(), format_comparison(comparison))};
}

std::string section_of_mesh_file(const fs::path& mesh_file, const std::string& plane_text, const fs::path& svg_file,
                                 const std::string& colour, double stretch) {
  const SectionPlane plane = parse_section_plane(plane_text);
  const TetMesh mesh = read_mesh_with_tets(mesh_file);
  const Section section = cut_mesh(mesh, plane);
  if (section.polygons.empty())
    throw InputError(location_in("--plane " + plane_text), "the plane misses the mesh: no tet crosses it",
                     "pick a value inside the mesh's bounding box");
  write_file_atomically(svg_file, section_svg(mesh, section, colour == "tag" ? SectionColour::Tag : SectionColour::Quality,
                                              stretch, mesh_file.filename().string()));
  return fmt::format("{}: cut at {}: {} tets, {} boundary face traces, area {:.6g}; wrote {}\n", mesh_file.string(),
                     plane_text, section.polygons.size(), section.boundary_traces.size(), section.area,
                     svg_file.string());
}

std::string plan_of_mesh_file(const fs::path& mesh_file, const fs::path& svg_file, long hide_tag) {
  const TetMesh mesh = read_mesh_with_tets(mesh_file);
  write_file_atomically(svg_file, plan_svg(mesh, mesh_file.filename().string(), hide_tag));
  return fmt::format("{}: plan view of {} boundary faces; wrote {}\n", mesh_file.string(), mesh.boundary.size(),
                     svg_file.string());
}

std::string convert_mesh_file(const fs::path& in_file, const fs::path& out_file, const std::string& format) {
  const TetMesh mesh = read_mesh_with_tets(in_file);
  const MeshFormat target = format_from_path(out_file, format);
  const std::vector<WrittenFile> written = write_tet_mesh(mesh, out_file, target);
  return fmt::format("wrote {} ({}: {} points, {} tets, {} boundary faces; fnv1a64 {})\n", out_file.string(),
                     format_extension(target), mesh.points.size(), mesh.tets.size(), mesh.boundary.size(),
                     written.front().fnv1a64_hex());
}

}  // namespace tetfront
