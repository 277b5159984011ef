// The stage sections after sizing (seeding, front, repair, smooth) and the output list.
#include <fmt/format.h>

#include "deck/detail/parse_sections.hpp"

namespace tetfront::deck::detail {

SeedingSection parse_seeding(const Reader& reader, const Section& seeding) {
  SeedingSection options;
  if (auto e = seeding.find("interval")) options.interval = reader.number(*e);
  if (auto e = seeding.find("coarse_interval")) {
    options.coarse_interval = reader.number(*e);
    if (options.interval && *options.coarse_interval < *options.interval)
      reader.fail(*e, fmt::format("seeding.coarse_interval ({}) is below seeding.interval ({})",
                                  *options.coarse_interval, *options.interval),
                  "the coarse pass uses the larger step");
  }
  if (auto e = seeding.find("boundary_clearance")) options.boundary_clearance = reader.number(*e);
  return options;
}

FrontSection parse_front(const Reader& reader, const Section& front) {
  FrontSection options;
  if (auto e = front.find("max_candidates")) options.max_candidates = reader.integer(*e);
  if (auto e = front.find("max_deferrals")) options.max_deferrals = reader.integer(*e);
  if (auto e = front.find("defer_below_quality")) options.defer_below_quality = reader.number(*e);
  if (auto e = front.find("regeneration_attempts"))
    options.regeneration_attempts = reader.integer(*e);
  if (auto e = front.find("allow_steiner")) options.allow_steiner = reader.boolean(*e);
  return options;
}

RepairOptions parse_repair(const Reader& reader, const Section& repair) {
  RepairOptions options;
  if (auto e = repair.find("enabled")) options.enabled = reader.boolean(*e);
  if (auto e = repair.find("min_dihedral_deg")) options.min_dihedral_deg = reader.number(*e);
  if (auto e = repair.find("target_quality")) options.target_quality = reader.number(*e);
  if (auto e = repair.find("max_rounds")) options.max_rounds = reader.integer(*e);
  if (auto e = repair.find("insert_vertices")) options.insert_vertices = reader.boolean(*e);
  return options;
}

RegressOptions parse_regress(const Reader& reader, const Section& regress) {
  RegressOptions options;
  options.golden = reader.existing_file(regress.require("golden"));
  if (auto e = regress.find("mesh")) options.mesh = reader.string(*e);
  if (auto e = regress.find("exact")) options.exact = reader.boolean(*e);
  if (auto e = regress.find("count_rel")) options.count_rel = reader.number(*e);
  if (auto e = regress.find("quality_abs")) options.quality_abs = reader.number(*e);
  if (auto e = regress.find("angle_deg")) options.angle_deg = reader.number(*e);
  if (auto e = regress.find("volume_rel")) options.volume_rel = reader.number(*e);
  if (auto e = regress.find("distance_rel")) options.distance_rel = reader.number(*e);
  options.where = regress.deck_mark();
  return options;
}

SmoothOptions parse_smooth(const Reader& reader, const Section& smooth) {
  SmoothOptions options;
  if (auto e = smooth.find("method"))
    options.method = reader.choice(*e) == "laplacian" ? SmoothMethod::Laplacian : SmoothMethod::Optimize;
  if (auto e = smooth.find("iterations")) options.iterations = reader.integer(*e);
  if (auto e = smooth.find("tolerance")) options.tolerance = reader.number(*e);
  if (auto e = smooth.find("flip_below_quality")) options.flip_below_quality = reader.number(*e);
  return options;
}

namespace {

// Two outputs that would write the same file. TetGen output writes <stem>.node/.ele/.face, so
// it is compared by the path without its extension.
std::string output_identity(const OutputSpec& spec) {
  std::filesystem::path target = spec.file.lexically_normal();
  if (spec.format == MeshFormat::TetGen) target.replace_extension();
  return target.generic_string();
}

constexpr const char* kKnownExtensions =
    "known extensions: .msh (msh22), .vtu (vtu), .mesh (medit), .node/.ele (tetgen); "
    "or give {file, format}";

OutputSpec parse_output_item(const Reader& reader, const Entry& element) {
  OutputSpec spec;
  spec.where = Reader::to_deck_mark(reader.mark_of(element));
  Entry file_entry = element;
  std::optional<Entry> format_entry;
  if (element.value.IsMap()) {
    const Section item(reader, element.value, reader.mark_of(element), "output[]",
                       element.display_path);
    file_entry = item.require("file");
    format_entry = item.find("format");
  } else if (!element.value.IsScalar()) {
    reader.fail(element, fmt::format("expected a file name or {{file, format}} for {}, got {}",
                                     element.display_path, describe_value(element.value)));
  }
  spec.file = reader.string(file_entry);
  if (format_entry) {
    spec.format = *format_from_name(reader.choice(*format_entry));
  } else if (auto format = format_from_extension(spec.file)) {
    spec.format = *format;
  } else {
    reader.fail(file_entry,
                fmt::format("cannot tell the format of '{}' from its extension", spec.file.string()),
                kKnownExtensions);
  }
  if (!spec.file.has_filename() || spec.file.filename() == "." || spec.file.filename() == "..")
    reader.fail(file_entry, fmt::format("'{}' is not a file name", spec.file.string()));
  return spec;
}

}  // namespace

std::vector<OutputSpec> parse_output(const Reader& reader, const std::optional<Entry>& output,
                                     const std::string& name) {
  if (!output)
    return {OutputSpec{name + ".msh", MeshFormat::Msh22, {}},
            OutputSpec{name + ".vtu", MeshFormat::Vtu, {}}};
  std::vector<OutputSpec> specs;
  std::vector<Entry> elements;
  if (output->value.IsSequence()) {
    for (std::size_t i = 0; i < output->value.size(); ++i) elements.push_back(reader.item(*output, i));
  } else if (output->value.IsScalar()) {
    elements.push_back(*output);  // `output: mesh.msh` is a list of one
  } else {
    reader.fail(*output, fmt::format("expected a list of file names for output, got {}",
                                     describe_value(output->value)));
  }
  for (const Entry& element : elements) {
    OutputSpec spec = parse_output_item(reader, element);
    for (const OutputSpec& earlier : specs)
      if (output_identity(earlier) == output_identity(spec))
        reader.fail(spec.where, fmt::format("output '{}' is written twice", spec.file.string()),
                    fmt::format("first listed at line {}, column {}", earlier.where.line,
                                earlier.where.column));
    specs.push_back(std::move(spec));
  }
  if (specs.empty()) reader.fail(*output, "output is empty", "list at least one file, or drop the key for the defaults");
  return specs;
}

void check_report_apart(const Reader& reader, const Entry& report, const std::filesystem::path& report_file,
                        const std::vector<OutputSpec>& outputs) {
  const std::string report_target = report_file.lexically_normal().generic_string();
  for (const OutputSpec& spec : outputs) {
    // A TetGen output writes three files: the report must be none of them.
    std::vector<std::filesystem::path> targets{spec.file.lexically_normal()};
    if (spec.format == MeshFormat::TetGen) {
      std::filesystem::path stem = targets.front();
      stem.replace_extension();
      targets = {std::filesystem::path(stem).replace_extension(".node"),
                 std::filesystem::path(stem).replace_extension(".ele"),
                 std::filesystem::path(stem).replace_extension(".face")};
    }
    for (const std::filesystem::path& target : targets) {
      if (target.generic_string() != report_target) continue;
      const std::string where = spec.where.line > 0 ? fmt::format("listed in output at line {}, column {}",
                                                                  spec.where.line, spec.where.column)
                                                    : std::string("one of the default outputs");
      reader.fail(report, fmt::format("report '{}' would overwrite the mesh output '{}'", report_file.string(),
                                      target.string()),
                  where + "; give the report another name, or report: false");
    }
  }
}

}  // namespace tetfront::deck::detail
