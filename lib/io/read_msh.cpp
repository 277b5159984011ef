// Gmsh .msh reader: format 2.2 (2.x) ASCII, 4.1 ASCII and 4.1 binary, as written by gmsh and tetfront.
//
// Sections read: $MeshFormat, $PhysicalNames, $Entities (4.1: the physical tag of each
// entity), $Nodes, $Elements; any other section ($Periodic, $NodeData, ...) is skipped to its
// $End marker. Nodes may come in any number of blocks with any (sparse, unordered) tags; they
// are kept in file order and looked up through a dense table when the tags are compact (max
// tag <= 4 n + 1024), else by binary search in a sorted copy. Elements of every type are read
// past by their node count (gmsh's table, types 1..31); triangles (type 2) and tetrahedra
// (type 4) are kept, in the order of their element tags (4.1 groups elements by entity, and
// tetfront writes the original order into the element tags). Tag of an element: its physical
// tag (2.x: first tag; 4.1: first physical tag of its entity), 0 if it has none. A tet mesh
// from gmsh may have no triangles: then `boundary` is empty and the caller derives it.
// Binary 4.1 (little endian, 8-byte sizes, as gmsh -bin writes) is read too; binary 2.2 is
// refused with a hint to re-save as ASCII. Cost O(file size + n log n).
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

// Nodes per element type (gmsh's MElement numbering), 0 = unknown type.
constexpr std::array<int, 32> kNodesPerType{0,  2,  3,  4,  4,  8,  6, 5,  3,  6,  9,  10, 27, 18, 14, 1,
                                            8,  20, 15, 13, 9,  10, 12, 15, 15, 21, 4,  5,  6,  20, 35, 56};
constexpr int kTriangleType = 2;
constexpr int kTetType = 4;

int nodes_per_type(TextCursor& in, std::int64_t type, std::int64_t element) {
  if (type < 1 || type >= static_cast<std::int64_t>(kNodesPerType.size()))
    in.fail(fmt::format("unknown element type {}", type), element);
  return kNodesPerType[static_cast<std::size_t>(type)];
}

// Node tag -> point index.
class NodeLookup {
 public:
  void build(const std::vector<std::uint64_t>& tags, TextCursor& in) {
    const std::uint64_t max_tag = tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
    if (max_tag <= 4 * tags.size() + 1024) {
      dense_.assign(max_tag + 1, kNoIndex);
      for (std::size_t i = 0; i < tags.size(); ++i) {
        if (dense_[tags[i]] != kNoIndex) in.fail(fmt::format("node tag {} appears twice in $Nodes", tags[i]));
        dense_[tags[i]] = static_cast<Index>(i);
      }
    } else {
      sorted_.resize(tags.size());
      for (std::size_t i = 0; i < tags.size(); ++i) sorted_[i] = {tags[i], static_cast<Index>(i)};
      std::sort(sorted_.begin(), sorted_.end());
      for (std::size_t i = 1; i < sorted_.size(); ++i)
        if (sorted_[i].first == sorted_[i - 1].first) in.fail(fmt::format("node tag {} appears twice in $Nodes", sorted_[i].first));
    }
    count_ = tags.size();
    built_ = true;
  }
  bool built() const { return built_; }
  std::size_t count() const { return count_; }
  Index find(std::int64_t tag) const {
    if (tag < 0) return kNoIndex;
    const auto t = static_cast<std::uint64_t>(tag);
    if (!dense_.empty() || sorted_.empty()) return t < dense_.size() ? dense_[t] : kNoIndex;
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::pair<std::uint64_t, Index>{t, 0});
    return it != sorted_.end() && it->first == t ? it->second : kNoIndex;
  }

 private:
  std::vector<Index> dense_;
  std::vector<std::pair<std::uint64_t, Index>> sorted_;
  std::size_t count_ = 0;
  bool built_ = false;
};

struct MshReader {
  explicit MshReader(TextCursor cursor) : in(std::move(cursor)) {}
  TextCursor in;
  bool version4 = false;
  bool binary = false;  // 4.1 binary: $Entities, $Nodes, $Elements are binary, little endian
  TetMesh mesh;
  std::vector<std::uint64_t> node_tags;
  NodeLookup nodes;
  std::map<std::pair<int, int>, Tag> entity_physical;  // (dim, entity tag) -> first physical tag
  std::vector<std::int64_t> triangle_ids, tet_ids;     // element tags, for the final order
  std::vector<std::pair<int, std::pair<Tag, std::string>>> physical_names;

  void expect_end(std::string_view section) {
    const std::string_view t = in.token();
    if (t != fmt::format("$End{}", section))
      in.fail(fmt::format("expected $End{}, got '{}'", section, t.empty() ? std::string_view("end of file") : t));
  }

  // Binary sections start after the newline that ends the section's name.
  BinaryCursor binary_cursor() const { return BinaryCursor(in.text(), in.file(), in.position()); }
  void finish_binary(const BinaryCursor& b) { in.skip_bytes(b.position() - in.position()); }

  void read_format() {
    const std::string_view version = in.token();
    if (version.empty()) in.fail("unexpected end of file: expected the version in $MeshFormat");
    if (version.substr(0, 2) == "2.") version4 = false;
    else if (version == "4.1") version4 = true;
    else in.fail(fmt::format("MSH version {} is not supported (2.2 and 4.1 are)", version));
    const auto file_type = in.next_int<int>("the file type (0 = ASCII, 1 = binary) after the version");
    const auto data_size = in.next_int<int>("the data size after the file type");
    in.next_line();
    if (file_type != 0) {
      if (!version4 || data_size != 8)
        throw InputError(in.location(), "binary .msh is only read in version 4.1 with 8-byte sizes",
                         "re-save it as ASCII: gmsh in.msh -save -format msh22 -o out.msh (or -format msh41)");
      binary = true;
      BinaryCursor b = binary_cursor();
      const auto one = b.read<std::int32_t>("the endianness marker (int 1)");
      if (one != 1) b.fail("big-endian binary .msh is not supported (re-save it as ASCII)");
      finish_binary(b);
    }
    expect_end("MeshFormat");
  }

  void read_physical_names() {
    const auto count = in.next_int<std::uint32_t>("the number of physical names");
    for (std::uint32_t k = 0; k < count; ++k) {
      const auto dim = in.next_int<int>("the dimension of a physical name");
      const auto tag = in.int_on_line<Tag>("the physical tag after its dimension");
      std::string_view name = in.rest_of_line();
      const std::size_t open = name.find('"');
      const std::size_t close = name.rfind('"');
      if (open == std::string_view::npos || close == open) in.fail("expected a quoted name after the physical tag");
      physical_names.push_back({dim, {tag, std::string(name.substr(open + 1, close - open - 1))}});
    }
    expect_end("PhysicalNames");
  }

  void read_entities() {
    std::array<std::uint64_t, 4> count{};
    for (int dim = 0; dim < 4; ++dim) count[dim] = in.next_int<std::uint64_t>("4 entity counts in $Entities");
    for (int dim = 0; dim < 4; ++dim) {
      for (std::uint64_t e = 0; e < count[dim]; ++e) {
        const auto tag = in.next_int<int>("an entity tag");
        const int box_values = dim == 0 ? 3 : 6;
        for (int k = 0; k < box_values; ++k) in.next_double("the entity's coordinates / bounding box");
        const auto physical_count = in.next_int<std::uint64_t>("the number of physical tags of an entity");
        for (std::uint64_t k = 0; k < physical_count; ++k) {
          const auto physical = in.next_int<Tag>("a physical tag of an entity");
          if (k == 0) entity_physical[{dim, tag}] = physical;
        }
        if (dim == 0) continue;
        const auto bounding = in.next_int<std::uint64_t>("the number of bounding entities");
        for (std::uint64_t k = 0; k < bounding; ++k) in.next_int<std::int64_t>("a bounding entity tag");
      }
    }
    expect_end("Entities");
  }

  Vec3 read_coordinates() {
    Vec3 p;
    p.x = in.next_double("3 coordinates after the node tag");
    p.y = in.double_on_line("3 coordinates after the node tag");
    p.z = in.double_on_line("3 coordinates after the node tag");
    return p;
  }

  void read_nodes() {
    if (nodes.built()) in.fail("a second $Nodes section");
    if (version4) {
      const auto blocks = in.next_int<std::uint64_t>("the number of node blocks");
      const auto total = in.next_int<std::uint64_t>("the number of nodes after the number of blocks");
      in.next_int<std::uint64_t>("the minimum node tag");
      in.next_int<std::uint64_t>("the maximum node tag");
      if (total > kNoIndex) in.fail("too many nodes");
      in.check_count(total, 8, "nodes");
      mesh.points.reserve(total);
      node_tags.reserve(total);
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const auto dim = in.next_int<int>("the entity dimension of a node block");
        in.int_on_line<int>("the entity tag of a node block");
        const auto parametric = in.int_on_line<int>("the 'parametric' flag of a node block");
        const auto size = in.int_on_line<std::uint64_t>("the number of nodes in the block");
        if (mesh.points.size() + size > total) in.fail(fmt::format("node blocks hold more than the {} nodes declared", total));
        for (std::uint64_t k = 0; k < size; ++k) node_tags.push_back(in.next_int<std::uint64_t>("a node tag"));
        for (std::uint64_t k = 0; k < size; ++k) {
          mesh.points.push_back(read_coordinates());
          for (int u = 0; u < (parametric != 0 ? dim : 0); ++u) in.double_on_line("the parametric coordinates");
        }
      }
      if (mesh.points.size() != total)
        in.fail(fmt::format("$Nodes declares {} nodes but its blocks hold {}", total, mesh.points.size()));
    } else {
      const auto total = in.next_int<std::uint32_t>("the number of nodes");
      in.check_count(total, 8, "nodes");
      mesh.points.reserve(total);
      node_tags.reserve(total);
      for (std::uint32_t k = 0; k < total; ++k) {
        node_tags.push_back(in.next_int<std::uint64_t>("a node tag"));
        mesh.points.push_back(read_coordinates());
      }
    }
    nodes.build(node_tags, in);
    expect_end("Nodes");
  }

  // Stores a triangle or tet; returns the position of a node tag not in $Nodes, or -1.
  int store_element(std::int64_t element, std::int64_t type, Tag physical, const std::int64_t* node_tags) {
    const int n = type == kTriangleType ? 3 : type == kTetType ? 4 : 0;
    std::array<Index, 4> ids{};
    for (int k = 0; k < n; ++k) {
      ids[static_cast<std::size_t>(k)] = nodes.find(node_tags[k]);
      if (ids[static_cast<std::size_t>(k)] == kNoIndex) return k;
    }
    if (type == kTriangleType) {
      mesh.boundary.push_back({ids[0], ids[1], ids[2]});
      mesh.boundary_tags.push_back(physical);
      triangle_ids.push_back(element);
    } else if (type == kTetType) {
      mesh.tets.push_back(ids);
      mesh.tet_regions.push_back(physical);
      tet_ids.push_back(element);
    }
    return -1;
  }

  std::string missing_node(std::int64_t element, std::int64_t type, std::int64_t tag) const {
    return fmt::format("{} {} refers to node {}, which is not in $Nodes ({} nodes)", type == kTriangleType ? "triangle" : "tetrahedron",
                       element, tag, nodes.count());
  }

  void read_element(std::int64_t element, std::int64_t type, Tag physical) {
    const int n = nodes_per_type(in, type, element);
    std::array<std::int64_t, 64> tags{};
    for (int k = 0; k < n; ++k) tags[static_cast<std::size_t>(k)] = in.next_int<std::int64_t>("the node tags of an element");
    const int bad = store_element(element, type, physical, tags.data());
    if (bad >= 0) in.fail(missing_node(element, type, tags[static_cast<std::size_t>(bad)]), element);
  }

  void read_elements() {
    if (!nodes.built()) in.fail("$Elements before $Nodes");
    if (version4) {
      const auto blocks = in.next_int<std::uint64_t>("the number of element blocks");
      const auto total = in.next_int<std::uint64_t>("the number of elements after the number of blocks");
      in.next_int<std::uint64_t>("the minimum element tag");
      in.next_int<std::uint64_t>("the maximum element tag");
      std::uint64_t seen = 0;
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const auto dim = in.next_int<int>("the entity dimension of an element block");
        const auto entity = in.int_on_line<int>("the entity tag of an element block");
        const auto type = in.int_on_line<std::int64_t>("the element type of an element block");
        const auto size = in.int_on_line<std::uint64_t>("the number of elements in the block");
        nodes_per_type(in, type, -1);
        const auto it = entity_physical.find({dim, entity});
        const Tag physical = it != entity_physical.end() ? it->second : 0;
        seen += size;
        if (seen > total) in.fail(fmt::format("element blocks hold more than the {} elements declared", total));
        for (std::uint64_t k = 0; k < size; ++k) {
          const auto element = in.next_int<std::int64_t>("an element tag");
          read_element(element, type, physical);
        }
      }
      if (seen != total) in.fail(fmt::format("$Elements declares {} elements but its blocks hold {}", total, seen));
    } else {
      const auto total = in.next_int<std::uint32_t>("the number of elements");
      for (std::uint32_t k = 0; k < total; ++k) {
        const auto element = in.next_int<std::int64_t>("an element number");
        const auto type = in.int_on_line<std::int64_t>("the element type after the element number");
        const auto tag_count = in.int_on_line<int>("the number of tags after the element type");
        if (tag_count < 0 || tag_count > 64) in.fail(fmt::format("element {} has {} tags", element, tag_count), element);
        Tag physical = 0;
        for (int t = 0; t < tag_count; ++t) {
          const auto value = in.int_on_line<std::int64_t>("the element's tags");
          if (t == 0) physical = static_cast<Tag>(value);
        }
        nodes_per_type(in, type, element);
        read_element(element, type, physical);
      }
    }
    expect_end("Elements");
  }

  void read_entities_binary() {
    BinaryCursor b = binary_cursor();
    std::array<std::uint64_t, 4> count{};
    for (int dim = 0; dim < 4; ++dim) count[dim] = b.read<std::uint64_t>("4 entity counts");
    for (int dim = 0; dim < 4; ++dim) {
      for (std::uint64_t e = 0; e < count[dim]; ++e) {
        const auto tag = b.read<std::int32_t>("an entity tag");
        b.require(sizeof(double) * (dim == 0 ? 3 : 6), "the entity's coordinates / bounding box");
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) b.read<double>("a coordinate");
        const auto physical_count = b.read<std::uint64_t>("the number of physical tags");
        b.require(physical_count * sizeof(std::int32_t), "the physical tags of an entity");
        for (std::uint64_t k = 0; k < physical_count; ++k) {
          const auto physical = b.read<std::int32_t>("a physical tag");
          if (k == 0) entity_physical[{dim, tag}] = physical;
        }
        if (dim == 0) continue;
        const auto bounding = b.read<std::uint64_t>("the number of bounding entities");
        b.require(bounding * sizeof(std::int32_t), "the bounding entities");
        for (std::uint64_t k = 0; k < bounding; ++k) b.read<std::int32_t>("a bounding entity");
      }
    }
    finish_binary(b);
    expect_end("Entities");
  }

  void read_nodes_binary() {
    if (nodes.built()) in.fail("a second $Nodes section");
    BinaryCursor b = binary_cursor();
    const auto blocks = b.read<std::uint64_t>("the number of node blocks");
    const auto total = b.read<std::uint64_t>("the number of nodes");
    b.read<std::uint64_t>("the minimum node tag");
    b.read<std::uint64_t>("the maximum node tag");
    if (total > kNoIndex) b.fail("too many nodes");
    b.require(total * 4 * sizeof(double), "the nodes' tags and coordinates");  // before reserving
    mesh.points.reserve(total);
    node_tags.reserve(total);
    for (std::uint64_t block = 0; block < blocks; ++block) {
      const auto dim = b.read<std::int32_t>("the entity dimension of a node block");
      b.read<std::int32_t>("the entity tag of a node block");
      const auto parametric = b.read<std::int32_t>("the 'parametric' flag of a node block");
      const auto size = b.read<std::uint64_t>("the number of nodes in the block");
      if (mesh.points.size() + size > total) b.fail(fmt::format("node blocks hold more than the {} nodes declared", total));
      const int values = 3 + (parametric != 0 ? std::clamp(dim, 0, 3) : 0);
      b.require(size * (1 + static_cast<std::uint64_t>(values)) * sizeof(double), "the nodes of a block");
      for (std::uint64_t k = 0; k < size; ++k) node_tags.push_back(b.read<std::uint64_t>("a node tag"));
      for (std::uint64_t k = 0; k < size; ++k) {
        const std::size_t at = b.position();
        double xyz[3];
        for (int c = 0; c < values; ++c) {
          const double v = b.read<double>("a coordinate");
          if (c < 3) xyz[c] = v;
        }
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
          BinaryCursor(in.text(), in.file(), at).fail(fmt::format("node {} has a non-finite coordinate", node_tags[mesh.points.size()]));
        mesh.points.push_back({xyz[0], xyz[1], xyz[2]});
      }
    }
    if (mesh.points.size() != total) b.fail(fmt::format("$Nodes declares {} nodes but its blocks hold {}", total, mesh.points.size()));
    nodes.build(node_tags, in);
    finish_binary(b);
    expect_end("Nodes");
  }

  void read_elements_binary() {
    if (!nodes.built()) in.fail("$Elements before $Nodes");
    BinaryCursor b = binary_cursor();
    const auto blocks = b.read<std::uint64_t>("the number of element blocks");
    const auto total = b.read<std::uint64_t>("the number of elements");
    b.read<std::uint64_t>("the minimum element tag");
    b.read<std::uint64_t>("the maximum element tag");
    std::uint64_t seen = 0;
    for (std::uint64_t block = 0; block < blocks; ++block) {
      const auto dim = b.read<std::int32_t>("the entity dimension of an element block");
      const auto entity = b.read<std::int32_t>("the entity tag of an element block");
      const auto type = b.read<std::int32_t>("the element type of an element block");
      const auto size = b.read<std::uint64_t>("the number of elements in the block");
      if (type < 1 || type >= static_cast<std::int32_t>(kNodesPerType.size())) b.fail(fmt::format("unknown element type {}", type));
      const int n = kNodesPerType[static_cast<std::size_t>(type)];
      seen += size;
      if (seen > total) b.fail(fmt::format("element blocks hold more than the {} elements declared", total));
      b.require(size * static_cast<std::uint64_t>(1 + n) * sizeof(std::uint64_t), "the elements of a block");
      const auto it = entity_physical.find({dim, entity});
      const Tag physical = it != entity_physical.end() ? it->second : 0;
      std::array<std::int64_t, 64> tags{};
      for (std::uint64_t k = 0; k < size; ++k) {
        const std::size_t at = b.position();
        const auto element = static_cast<std::int64_t>(b.read<std::uint64_t>("an element tag"));
        for (int c = 0; c < n; ++c) tags[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(b.read<std::uint64_t>("a node tag"));
        const int bad = store_element(element, type, physical, tags.data());
        if (bad >= 0) BinaryCursor(in.text(), in.file(), at).fail(missing_node(element, type, tags[static_cast<std::size_t>(bad)]), element);
      }
    }
    if (seen != total) b.fail(fmt::format("$Elements declares {} elements but its blocks hold {}", total, seen));
    finish_binary(b);
    expect_end("Elements");
  }

  void skip_section(std::string_view name) {
    const std::string end = fmt::format("$End{}", name);
    const std::size_t at = in.text().find(end, in.position());
    if (at == std::string_view::npos) in.fail(fmt::format("section ${} has no {}", name, end));
    in.skip_bytes(at + end.size() - in.position());
  }

  template <class Cell>
  static void order_by_ids(std::vector<std::int64_t>& ids, std::vector<Cell>& cells, std::vector<Tag>& tags) {
    if (std::is_sorted(ids.begin(), ids.end())) return;
    std::vector<std::size_t> order(ids.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    std::vector<Cell> sorted_cells(cells.size());
    std::vector<Tag> sorted_tags(tags.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted_cells[i] = cells[order[i]];
      sorted_tags[i] = tags[order[i]];
    }
    cells = std::move(sorted_cells);
    tags = std::move(sorted_tags);
  }

  TetMesh read() {
    const std::string_view first = in.token();
    if (first != "$MeshFormat") in.fail("expected $MeshFormat at the start of a .msh file");
    read_format();
    for (;;) {
      const std::string_view section = in.token();
      if (section.empty()) break;
      if (section.front() != '$') in.fail(fmt::format("expected a section ($Nodes, $Elements, ...), got '{}'", section));
      const std::string_view name = section.substr(1);
      const bool binary_section = binary && (name == "Entities" || name == "Nodes" || name == "Elements");
      if (binary_section) in.next_line();  // the data starts after the newline
      if (name == "PhysicalNames") read_physical_names();
      else if (name == "Entities" && binary) read_entities_binary();
      else if (name == "Entities" && version4) read_entities();
      else if (name == "Nodes") binary ? read_nodes_binary() : read_nodes();
      else if (name == "Elements") binary ? read_elements_binary() : read_elements();
      else skip_section(name);
    }
    if (!nodes.built()) in.fail("no $Nodes section");
    order_by_ids(triangle_ids, mesh.boundary, mesh.boundary_tags);
    order_by_ids(tet_ids, mesh.tets, mesh.tet_regions);
    for (auto& [dim, named] : physical_names) {
      if (dim == 2) mesh.boundary_names[named.first] = named.second;
      if (dim == 3) mesh.region_names[named.first] = named.second;
    }
    return std::move(mesh);
  }
};

}  // namespace

TetMesh read_msh(std::string_view content, const std::string& file) {
  MshReader reader(TextCursor(content, file));
  return reader.read();
}

}  // namespace tetfront::io_detail
