// Gmsh MSH 2.2 and 4.1 ASCII writers (format described in write_mesh.hpp and at
// gmsh.info/doc/texinfo/gmsh.html#MSH-file-format). Cost O(#points + #cells).
#include <algorithm>

#include "io/detail/mesh_view.hpp"

namespace tetfront::io_detail {

namespace {

constexpr int kTriangleType = 2;
constexpr int kTetType = 4;

void write_header(TextSink& out, std::string_view version) {
  out.print("$MeshFormat\n{} 0 8\n$EndMeshFormat\n", version);
}

void write_physical_names(TextSink& out, const std::vector<Tag>& boundary, const std::vector<Tag>& regions,
                          const MeshView& mesh) {
  out.print("$PhysicalNames\n{}\n", boundary.size() + regions.size());
  for (Tag t : boundary) {
    const auto it = mesh.boundary_names->find(t);
    out.print("2 {} \"{}\"\n", t, it != mesh.boundary_names->end() ? clean_name(it->second) : fmt::format("tag{}", t));
  }
  for (Tag t : regions) {
    const auto it = mesh.region_names->find(t);
    out.print("3 {} \"{}\"\n", t, it != mesh.region_names->end() ? clean_name(it->second) : fmt::format("region{}", t));
  }
  out.print("$EndPhysicalNames\n");
}

// Element indices grouped by tag (ascending), each group in array order: a counting sort.
std::vector<std::size_t> group_by_tag(std::span<const Tag> tags, const std::vector<Tag>& distinct) {
  std::vector<std::size_t> start(distinct.size() + 1, 0);
  auto slot = [&](Tag t) { return static_cast<std::size_t>(std::lower_bound(distinct.begin(), distinct.end(), t) - distinct.begin()); };
  for (Tag t : tags) ++start[slot(t) + 1];
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<std::size_t> order(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) order[start[slot(tags[i])]++] = i;
  return order;
}

template <std::size_t N>
Box3 cells_box(const MeshView& mesh, std::span<const std::array<Index, N>> cells, std::span<const Tag> tags, Tag tag) {
  Box3 box;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (tags[i] == tag)
      for (Index v : cells[i]) box.add(mesh.points[v]);
  if (box.empty()) box.add(Vec3{});
  return box;
}

}  // namespace

void write_msh22(const MeshView& mesh, AtomicFile& file) {
  TextSink out(file);
  write_header(out, "2.2");
  write_physical_names(out, used_tags(mesh.triangle_tags, mesh.boundary_names), used_tags(mesh.regions, mesh.region_names), mesh);
  out.print("$Nodes\n{}\n", mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    out.print_compiled(FMT_COMPILE("{} {:.17g} {:.17g} {:.17g}\n"), i + 1, p.x, p.y, p.z);
  }
  out.print("$EndNodes\n$Elements\n{}\n", mesh.triangles.size() + mesh.tets.size());
  std::size_t element = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const TriangleIds& f = mesh.triangles[i];
    const Tag t = mesh.triangle_tags[i];
    out.print_compiled(FMT_COMPILE("{} {} 2 {} {} {} {} {}\n"), ++element, kTriangleType, t, t, f[0] + 1, f[1] + 1,
                       f[2] + 1);
  }
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const TetIds& e = mesh.tets[i];
    const Tag t = mesh.regions[i];
    out.print_compiled(FMT_COMPILE("{} {} 2 {} {} {} {} {} {}\n"), ++element, kTetType, t, t, e[0] + 1, e[1] + 1,
                       e[2] + 1, e[3] + 1);
  }
  out.print("$EndElements\n");
  out.flush();
}

void write_msh41(const MeshView& mesh, AtomicFile& file) {
  TextSink out(file);
  const std::vector<Tag> boundary = used_tags(mesh.triangle_tags, nullptr);
  const std::vector<Tag> regions = used_tags(mesh.regions, nullptr);
  write_header(out, "4.1");
  write_physical_names(out, used_tags(mesh.triangle_tags, mesh.boundary_names), used_tags(mesh.regions, mesh.region_names), mesh);

  // Entities: surface <tag> for each boundary tag, volume <region> for each region. A mesh with
  // no cells still needs an entity to hold its nodes: volume 1, without a physical group.
  const bool placeholder_volume = boundary.empty() && regions.empty();
  out.print("$Entities\n0 0 {} {}\n", boundary.size(), regions.size() + (placeholder_volume ? 1 : 0));
  for (Tag t : boundary) {
    const Box3 b = cells_box<3>(mesh, mesh.triangles, mesh.triangle_tags, t);
    out.print("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} 1 {} 0\n", t, b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z, t);
  }
  for (Tag t : regions) {
    const Box3 b = cells_box<4>(mesh, mesh.tets, mesh.regions, t);
    out.print("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} 1 {} 0\n", t, b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z, t);
  }
  if (placeholder_volume) out.print("1 0 0 0 0 0 0 0 0\n");
  out.print("$EndEntities\n");

  // Nodes: one block, on the first volume (or the first surface when there are no tets).
  const std::size_t n = mesh.points.size();
  const int node_dim = regions.empty() && !boundary.empty() ? 2 : 3;
  const Tag node_entity = !regions.empty() ? regions.front() : !boundary.empty() ? boundary.front() : 1;
  out.print("$Nodes\n{} {} {} {}\n", n > 0 ? 1 : 0, n, n > 0 ? 1 : 0, n);
  if (n > 0) {
    out.print("{} {} 0 {}\n", node_dim, node_entity, n);
    for (std::size_t i = 0; i < n; ++i) out.print_compiled(FMT_COMPILE("{}\n"), i + 1);
    for (const Vec3& p : mesh.points) out.print_compiled(FMT_COMPILE("{:.17g} {:.17g} {:.17g}\n"), p.x, p.y, p.z);
  }
  out.print("$EndNodes\n");

  // Elements: one block per tag; element numbers keep the array order (triangles first).
  const std::size_t triangle_count = mesh.triangles.size();
  const std::size_t total = triangle_count + mesh.tets.size();
  out.print("$Elements\n{} {} {} {}\n", boundary.size() + regions.size(), total, total > 0 ? 1 : 0, total);
  const std::vector<std::size_t> triangle_order = group_by_tag(mesh.triangle_tags, boundary);
  std::size_t k = 0;
  for (Tag t : boundary) {
    std::size_t end = k;
    while (end < triangle_order.size() && mesh.triangle_tags[triangle_order[end]] == t) ++end;
    out.print("2 {} {} {}\n", t, kTriangleType, end - k);
    for (; k < end; ++k) {
      const TriangleIds& f = mesh.triangles[triangle_order[k]];
      out.print_compiled(FMT_COMPILE("{} {} {} {}\n"), triangle_order[k] + 1, f[0] + 1, f[1] + 1, f[2] + 1);
    }
  }
  const std::vector<std::size_t> tet_order = group_by_tag(mesh.regions, regions);
  k = 0;
  for (Tag t : regions) {
    std::size_t end = k;
    while (end < tet_order.size() && mesh.regions[tet_order[end]] == t) ++end;
    out.print("3 {} {} {}\n", t, kTetType, end - k);
    for (; k < end; ++k) {
      const TetIds& e = mesh.tets[tet_order[k]];
      out.print_compiled(FMT_COMPILE("{} {} {} {} {}\n"), triangle_count + tet_order[k] + 1, e[0] + 1, e[1] + 1, e[2] + 1,
                         e[3] + 1);
    }
  }
  out.print("$EndElements\n");
  out.flush();
}

}  // namespace tetfront::io_detail
