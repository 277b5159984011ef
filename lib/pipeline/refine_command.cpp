// tetfront refine: an existing mesh divided locally, improved in the divided zone only, and
// written (commands.hpp, RefineRequest).
#include <chrono>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/json_writer.hpp"
#include "io/atomic_file.hpp"
#include "io/write_mesh.hpp"
#include "pipeline/boundary_projectors.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stage_options.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "quality/quality_report.hpp"
#include "quality/quality_stats.hpp"
#include "quality/validate.hpp"
#include "smooth/improve_within.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

// The deck to take the refine block and the options from: the file's, or the defaults.
deck::Deck request_deck(const RefineRequest& request) {
  if (!request.deck_file.empty()) return deck::load_deck(request.deck_file, request.overrides);
  if (!request.overrides.empty())
    throw InputError(location_in(request.overrides.front().text()), "there is no deck to set a value in",
                     "give the deck with --deck FILE, or use refine's own options (--box, --levels, ...)");
  deck::Deck deck;
  deck.name = request.mesh_file.stem().string();
  deck.deck_file = "(command line)";
  return deck;
}

// The command line's regions, boundaries and elements added to the deck's refine block.
void add_command_line_rules(const RefineRequest& request, deck::Deck& deck) {
  const bool any = !request.boxes.empty() || !request.spheres.empty() || !request.boundaries.empty() ||
                   !request.elements_file.empty();
  if (!any) return;
  if (!deck.refine) deck.refine = deck::RefineSection{};
  for (const auto& b : request.boxes) {
    deck::RefineShapeRegion region;
    deck::RefineBox box{{b[0], b[1], b[2]}, {b[3], b[4], b[5]}};
    for (std::size_t i = 0; i < 3; ++i)
      if (!(box.max[i] > box.min[i]))
        throw InputError(location_in("--box"), fmt::format("the box's max {} must exceed its min {} in every coordinate",
                                                          fmt::join(box.max, ","), fmt::join(box.min, ",")),
                         "give --box xmin,ymin,zmin,xmax,ymax,zmax");
    region.region = box;
    region.levels = request.levels;
    deck.refine->regions.push_back(region);
  }
  for (const auto& s : request.spheres) {
    deck::RefineShapeRegion region;
    if (!(s[3] > 0.0)) throw InputError(location_in("--sphere"), fmt::format("the sphere's radius {} must be > 0", s[3]), "give --sphere x,y,z,radius");
    region.region = deck::SphereShape{{s[0], s[1], s[2]}, s[3]};
    region.levels = request.levels;
    deck.refine->regions.push_back(region);
  }
  for (const std::string& tag : request.boundaries) {
    deck::RefineBoundary boundary;
    boundary.tag = tag;
    boundary.levels = request.levels;
    deck.refine->boundaries.push_back(boundary);
  }
  if (!request.elements_file.empty()) {
    deck::RefineElements elements;
    elements.file = fs::absolute(request.elements_file);
    elements.above = request.above;
    elements.levels = request.levels;
    deck.refine->elements = elements;
  }
}

void check_valid(const char* what, const TetMesh& mesh) {
  ValidateOptions options;
  options.check_overlaps = false;
  const SurfaceMesh boundary = boundary_surface(mesh);
  const ValidationReport report = validate_mesh(mesh, &boundary, options);
  if (!report.valid())
    throw InternalError(fmt::format("refine: the mesh after {} is invalid ({} defects); nothing was written:\n{}", what,
                                    report.defect_count(), report.summary()));
}

std::string figures_line(const StageReport& report) {
  std::string line;
  for (const auto& [name, value] : report.figures) line += fmt::format("{}{}={:.6g}", line.empty() ? "" : ", ", name, value);
  return line;
}

}  // namespace

std::string refine_mesh_file(const RefineRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  deck::Deck deck = request_deck(request);
  add_command_line_rules(request, deck);
  if (!deck.refine || deck.refine->empty())
    throw InputError(location_in(request.deck_file.empty() ? "(command line)" : request.deck_file.string()),
                     "nothing to refine", "give --box, --sphere, --boundary or --elements, or a deck with a refine block");
  const MeshFormat format = format_from_path(request.output_file, request.format);
  const double scale = exact_vertical_scale(request.vertical_scale.value_or(deck.domain.vertical_scale));

  const TetMesh input = read_mesh_with_tets(request.mesh_file);
  const QualityStats quality_before = compute_quality(input);
  TetMesh mesh = stretch_z(input, scale);

  // refine.oversize compares with the deck's sizing field, built here from the mesh's boundary.
  std::optional<SizingField> sizing;
  if (deck.refine->oversize) {
    StageReport size_report;
    sizing = stages::size_stage(stages::sizing_options(deck), boundary_surface(mesh), stages::meshing_space(deck, scale),
                                size_report);
  }
  StageReport refine_report;
  refine_report.stage = "refine";
  refine::TargetInputs inputs;
  inputs.vertical_scale = scale;
  inputs.sizing = sizing ? &*sizing : nullptr;
  const std::size_t input_points = mesh.points.size();
  // A deck with shapes, a coastal domain or domain.remesh: the new boundary points go onto that
  // geometry (pipeline/boundary_projectors.hpp); else they stay on the facets.
  const refine::BoundaryProjectors projectors =
      request.deck_file.empty() ? refine::BoundaryProjectors{}
                                : stages::boundary_projectors_from_deck(deck, scale, mesh.boundary_names);
  mesh = stages::refine_stage(deck, mesh, std::move(inputs), refine_report, projectors);
  spdlog::info("refine  {}", figures_line(refine_report));
  check_valid("division", mesh);
  // Division conserves the volume; moving new boundary points onto the true geometry changes it
  // by exactly what the moved stars' tets gained or lost (snap_volume_change, summed by the
  // pass): the enclosed volume must be the input's plus that, to the same tolerance.
  const double volume_in = enclosed_volume(boundary_surface(input)), volume_out = enclosed_volume(boundary_surface(mesh));
  const double volume_expected = volume_in * scale + refine_report.figure("snap_volume_change", 0.0);
  if (std::abs(volume_out - volume_expected) > 1e-12 * std::abs(volume_in * scale) * 8.0)
    throw InternalError(fmt::format("refine: the divided mesh encloses {} instead of {}", volume_out, volume_expected));

  std::string improved;
  if (request.improve) {
    std::vector<bool> new_points(mesh.points.size(), false);
    for (std::size_t v = input_points; v < mesh.points.size(); ++v) new_points[v] = true;
    smooth::ImproveWithinReport report;
    mesh = smooth::improve_within(std::move(mesh), smooth::tets_around_points(mesh, new_points), deck.repair, deck.smooth,
                                  report);
    check_valid("repair and smoothing", mesh);
    improved = fmt::format("improved the {} tets of the divided zone and one ring around it ({} interface faces kept): "
                           "{} slivers before repair, {} after; {} smoothing passes\n",
                           report.tets_chosen, report.interface_faces, report.repair.slivers_before,
                           report.repair.slivers_after, report.smooth.passes.size());
  }
  mesh = stretch_z(std::move(mesh), 1.0 / scale);
  const QualityStats quality_after = compute_quality(mesh);
  const std::vector<WrittenFile> written = write_tet_mesh(mesh, request.output_file, format);
  if (!request.report_file.empty()) {
    JsonWriter json;
    json.begin_object();
    json.field("tetfront_refine_report", 1);
    json.field("mesh", request.mesh_file.generic_string());
    json.field("output", request.output_file.generic_string());
    json.field("fnv1a64", written.front().fnv1a64_hex());
    json.key("figures").begin_object();
    for (const auto& [name, value] : refine_report.figures) json.field(name, value);
    json.end_object();
    json.key("quality_before");
    write_quality_json(json, quality_before);
    json.key("quality");
    write_quality_json(json, quality_after);
    json.end_object();
    write_file_atomically(request.report_file, json.str());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string text = fmt::format("refined {} ({} tets) in {:.2f} s: {} division step(s), {} tets flagged, {} tets\n",
                                 request.mesh_file.string(), input.tets.size(), seconds,
                                 refine_report.figure("steps"), refine_report.figure("flagged"), mesh.tets.size());
  for (const std::string& note : refine_report.notes) text += note + "\n";
  text += improved;
  auto summary = [](const QualityStats& q) {
    return fmt::format("{} tets, mean radius ratio {:.4f}, min {:.4f}, dihedral {:.2f} to {:.2f} deg, {} slivers", q.tet_count,
                       q.rho_mean, q.rho_min, q.dihedral_min_deg, q.dihedral_max_deg, q.sliver_count);
  };
  text += "quality before: " + summary(quality_before) + "\nquality after:  " + summary(quality_after) + "\n";
  text += fmt::format("wrote {} ({}: {} points, {} tets, {} boundary faces; fnv1a64 {})\n", request.output_file.string(),
                      format_extension(format), mesh.points.size(), mesh.tets.size(), mesh.boundary.size(),
                      written.front().fnv1a64_hex());
  return text;
}

}  // namespace tetfront
