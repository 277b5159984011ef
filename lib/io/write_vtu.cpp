// VTK XML UnstructuredGrid writer with raw appended data (layout in write_mesh.hpp).
// Each appended block is a UInt64 byte count followed by the little-endian values; the XML
// offsets count from the byte after the '_' marker. Cost O(#points + #cells); the binary
// blocks are produced from the mesh's arrays a chunk at a time as they are written (no copy).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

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

// The appended blocks, in order, with their XML declarations. A block is declared with its
// value count and a function giving value i; the values are produced only when the blocks are
// written, a chunk at a time, so no copy of the mesh's arrays is held (the writer's memory is
// O(chunk), not ~50 bytes per tet).
class AppendedData {
 public:
  template <class T, class Value>
  void add(std::string declaration, std::size_t count, Value value) {
    declarations_.push_back(fmt::format("{} format=\"appended\" offset=\"{}\"/>", declaration, offset_));
    const std::uint64_t bytes = count * sizeof(T);
    offset_ += sizeof(std::uint64_t) + bytes;
    writers_.push_back([count, bytes, value](AtomicFile& file) {
      file.write(&bytes, sizeof bytes);
      T chunk[kChunkValues];
      for (std::size_t begin = 0; begin < count; begin += kChunkValues) {
        const std::size_t end = std::min(count, begin + kChunkValues);
        for (std::size_t i = begin; i < end; ++i) chunk[i - begin] = value(i);
        file.write(chunk, (end - begin) * sizeof(T));
      }
    });
  }
  const std::string& declaration(std::size_t k) const { return declarations_[k]; }
  void write(AtomicFile& file) const {
    for (const auto& writer : writers_) writer(file);
  }

 private:
  static constexpr std::size_t kChunkValues = 4096;
  std::vector<std::string> declarations_;
  std::vector<std::function<void(AtomicFile&)>> writers_;
  std::uint64_t offset_ = 0;
};

void write_header(TextSink& out) {
  out.print("<?xml version=\"1.0\"?>\n");
  out.print("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
  out.print("  <UnstructuredGrid>\n");
}

}  // namespace

void write_vtu(const MeshView& mesh, AtomicFile& file) {
  // Cells: the tets, then the triangles. Cell c < tets is tet c, else triangle c - tets.
  const std::size_t tets = mesh.tets.size();
  const std::size_t cells = tets + mesh.triangles.size();
  const std::size_t tet_ids = 4 * tets;
  const MeshView* m = &mesh;
  AppendedData data;
  data.add<double>("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", 3 * mesh.points.size(),
                   [m](std::size_t i) { return m->points[i / 3][static_cast<int>(i % 3)]; });
  data.add<std::int64_t>("<DataArray type=\"Int64\" Name=\"connectivity\"", tet_ids + 3 * mesh.triangles.size(),
                         [m, tet_ids](std::size_t i) -> std::int64_t {
                           return i < tet_ids ? m->tets[i / 4][i % 4] : m->triangles[(i - tet_ids) / 3][(i - tet_ids) % 3];
                         });
  data.add<std::int64_t>("<DataArray type=\"Int64\" Name=\"offsets\"", cells, [tets](std::size_t c) {
    return static_cast<std::int64_t>(c < tets ? 4 * (c + 1) : 4 * tets + 3 * (c - tets + 1));
  });
  data.add<std::uint8_t>("<DataArray type=\"UInt8\" Name=\"types\"", cells,
                         [tets](std::size_t c) { return c < tets ? kVtkTetra : kVtkTriangle; });
  data.add<std::int32_t>("<DataArray type=\"Int32\" Name=\"tag\"", cells, [m, tets](std::size_t c) {
    return static_cast<std::int32_t>(c < tets ? m->regions[c] : m->triangle_tags[c - tets]);
  });
  data.add<double>("<DataArray type=\"Float64\" Name=\"quality\"", cells, [m, tets](std::size_t c) {
    const auto& p = m->points;
    if (c < tets) {
      const TetIds& e = m->tets[c];
      return tet_radius_ratio(p[e[0]], p[e[1]], p[e[2]], p[e[3]]);
    }
    const TriangleIds& f = m->triangles[c - tets];
    return triangle_radius_ratio(p[f[0]], p[f[1]], p[f[2]]);
  });
  data.add<std::uint8_t>("<DataArray type=\"UInt8\" Name=\"dim\"", cells,
                         [tets](std::size_t c) { return static_cast<std::uint8_t>(c < tets ? 3 : 2); });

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
  const std::vector<Vec3>* xyz = &points;
  AppendedData data;
  data.add<double>("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", 3 * n,
                   [xyz](std::size_t i) { return (*xyz)[i / 3][static_cast<int>(i % 3)]; });
  data.add<std::int64_t>("<DataArray type=\"Int64\" Name=\"connectivity\"", n,
                         [](std::size_t i) { return static_cast<std::int64_t>(i); });
  data.add<std::int64_t>("<DataArray type=\"Int64\" Name=\"offsets\"", n,
                         [](std::size_t i) { return static_cast<std::int64_t>(i + 1); });
  data.add<std::uint8_t>("<DataArray type=\"UInt8\" Name=\"types\"", n, [](std::size_t) { return kVtkVertex; });
  const bool has_scalar = !point_scalar.empty();
  const std::vector<double>* scalar = &point_scalar;
  if (has_scalar)
    data.add<double>(fmt::format("<DataArray type=\"Float64\" Name=\"{}\"", xml_escape(scalar_name)), n,
                     [scalar](std::size_t i) { return (*scalar)[i]; });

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
