// VTK XML UnstructuredGrid writer with raw appended data (layout in write_mesh.hpp).
// Each appended block is a UInt64 byte count followed by the little-endian values; the XML
// offsets count from the byte after the '_' marker. Cost O(#points + #cells); the binary
// blocks are written straight from typed buffers.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "geom/tet_measures.hpp"
#include "io/detail/mesh_view.hpp"
#include "io/write_mesh.hpp"

namespace tetfront::io_detail {

namespace {

static_assert(std::endian::native == std::endian::little, "the VTU writer writes host-order data as LittleEndian");

constexpr std::uint8_t kVtkVertex = 1;
constexpr std::uint8_t kVtkTriangle = 5;
constexpr std::uint8_t kVtkTetra = 10;

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// 2 r_in / R_circ of a triangle = 16 A^2 / (perimeter * product of the edges): 1 when equilateral,
// 0 when degenerate.
double triangle_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double ab = distance(a, b), bc = distance(b, c), ca = distance(c, a);
  const double twice_area = norm(cross(b - a, c - a));
  const double denominator = (ab + bc + ca) * ab * bc * ca;
  return denominator > 0.0 ? std::fmin(1.0, 4.0 * twice_area * twice_area / denominator) : 0.0;
}

// The appended blocks, in order, with their XML declarations.
class AppendedData {
 public:
  template <class T>
  void add(std::string declaration, std::vector<T> values) {
    declarations_.push_back(fmt::format("{} format=\"appended\" offset=\"{}\"/>", declaration, offset_));
    Block block;
    block.bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(block.bytes.data(), values.data(), block.bytes.size());
    offset_ += sizeof(std::uint64_t) + block.bytes.size();
    blocks_.push_back(std::move(block));
  }
  const std::string& declaration(std::size_t k) const { return declarations_[k]; }
  void write(AtomicFile& file) const {
    for (const Block& b : blocks_) {
      const std::uint64_t size = b.bytes.size();
      file.write(&size, sizeof size);
      file.write(b.bytes.data(), b.bytes.size());
    }
  }

 private:
  struct Block {
    std::vector<char> bytes;
  };
  std::vector<std::string> declarations_;
  std::vector<Block> blocks_;
  std::uint64_t offset_ = 0;
};

void write_header(TextSink& out) {
  out.print("<?xml version=\"1.0\"?>\n");
  out.print("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
  out.print("  <UnstructuredGrid>\n");
}

std::vector<double> flat_points(std::span<const Vec3> points) {
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const Vec3& p : points) {
    xyz.push_back(p.x);
    xyz.push_back(p.y);
    xyz.push_back(p.z);
  }
  return xyz;
}

}  // namespace

void write_vtu(const MeshView& mesh, AtomicFile& file) {
  const std::size_t cells = mesh.tets.size() + mesh.triangles.size();
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types, dims;
  std::vector<std::int32_t> tags;
  std::vector<double> quality;
  connectivity.reserve(4 * mesh.tets.size() + 3 * mesh.triangles.size());
  offsets.reserve(cells);
  types.reserve(cells);
  dims.reserve(cells);
  tags.reserve(cells);
  quality.reserve(cells);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const TetIds& e = mesh.tets[t];
    for (Index v : e) connectivity.push_back(v);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(kVtkTetra);
    dims.push_back(3);
    tags.push_back(mesh.regions[t]);
    quality.push_back(tet_radius_ratio(mesh.points[e[0]], mesh.points[e[1]], mesh.points[e[2]], mesh.points[e[3]]));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const TriangleIds& f = mesh.triangles[t];
    for (Index v : f) connectivity.push_back(v);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(kVtkTriangle);
    dims.push_back(2);
    tags.push_back(mesh.triangle_tags[t]);
    quality.push_back(triangle_radius_ratio(mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]]));
  }
  AppendedData data;
  data.add("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", flat_points(mesh.points));
  data.add("<DataArray type=\"Int64\" Name=\"connectivity\"", std::move(connectivity));
  data.add("<DataArray type=\"Int64\" Name=\"offsets\"", std::move(offsets));
  data.add("<DataArray type=\"UInt8\" Name=\"types\"", std::move(types));
  data.add("<DataArray type=\"Int32\" Name=\"tag\"", std::move(tags));
  data.add("<DataArray type=\"Float64\" Name=\"quality\"", std::move(quality));
  data.add("<DataArray type=\"UInt8\" Name=\"dim\"", std::move(dims));

  TextSink out(file);
  write_header(out);
  const std::vector<Tag> boundary = used_tags(mesh.triangle_tags, mesh.boundary_names);
  const std::vector<Tag> regions = used_tags(mesh.regions, mesh.region_names);
  if (!boundary.empty() || !regions.empty()) {
    out.print("    <FieldData>\n");
    auto name_array = [&](const TagNames* names, Tag tag, int dim, std::string_view fallback) {
      const auto it = names->find(tag);
      const std::string name = it != names->end() ? it->second : fmt::format("{}{}", fallback, tag);
      out.print("      <DataArray type=\"Int32\" Name=\"{}\" NumberOfTuples=\"1\" NumberOfComponents=\"2\" format=\"ascii\">{} {}</DataArray>\n",
                xml_escape(name), tag, dim);
    };
    for (Tag t : boundary) name_array(mesh.boundary_names, t, 2, "tag");
    for (Tag t : regions) name_array(mesh.region_names, t, 3, "region");
    out.print("    </FieldData>\n");
  }
  out.print("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", mesh.points.size(), cells);
  out.print("      <Points>\n        {}\n      </Points>\n", data.declaration(0));
  out.print("      <Cells>\n        {}\n        {}\n        {}\n      </Cells>\n", data.declaration(1), data.declaration(2),
            data.declaration(3));
  out.print("      <CellData Scalars=\"tag\">\n        {}\n        {}\n        {}\n      </CellData>\n", data.declaration(4),
            data.declaration(5), data.declaration(6));
  out.print("    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _");
  out.flush();
  data.write(file);
  out.print("\n  </AppendedData>\n</VTKFile>\n");
  out.flush();
}

}  // namespace tetfront::io_detail

namespace tetfront {

WrittenFile write_points_vtu(const std::vector<Vec3>& points, const std::vector<double>& point_scalar,
                             std::string scalar_name, const std::filesystem::path& path) {
  using namespace io_detail;
  if (!point_scalar.empty() && point_scalar.size() != points.size())
    throw InternalError(fmt::format("writing {}: {} points but {} values of '{}'", path.string(), points.size(),
                                    point_scalar.size(), scalar_name));
  const std::size_t n = points.size();
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  AppendedData data;
  data.add("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", flat_points(points));
  data.add("<DataArray type=\"Int64\" Name=\"connectivity\"", std::move(connectivity));
  data.add("<DataArray type=\"Int64\" Name=\"offsets\"", std::move(offsets));
  data.add("<DataArray type=\"UInt8\" Name=\"types\"", std::vector<std::uint8_t>(n, kVtkVertex));
  const bool has_scalar = !point_scalar.empty();
  if (has_scalar) data.add(fmt::format("<DataArray type=\"Float64\" Name=\"{}\"", xml_escape(scalar_name)), point_scalar);

  AtomicFile file(path);
  TextSink out(file);
  write_header(out);
  out.print("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  if (has_scalar) out.print("      <PointData Scalars=\"{}\">\n        {}\n      </PointData>\n", xml_escape(scalar_name), data.declaration(4));
  out.print("      <Points>\n        {}\n      </Points>\n", data.declaration(0));
  out.print("      <Cells>\n        {}\n        {}\n        {}\n      </Cells>\n", data.declaration(1), data.declaration(2),
            data.declaration(3));
  out.print("    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _");
  out.flush();
  data.write(file);
  out.print("\n  </AppendedData>\n</VTKFile>\n");
  out.flush();
  file.commit();
  return written_file(file);
}

}  // namespace tetfront
