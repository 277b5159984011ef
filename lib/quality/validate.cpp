#include "quality/validate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <span>
#include <unordered_map>

#include <fmt/format.h>

#include "geom/predicates.hpp"
#include "geom/tet_measures.hpp"
#include "mesh/adjacency.hpp"
#include "quality/detail/overlap_check.hpp"

namespace tetfront {

const char* to_string(DefectKind kind) {
  switch (kind) {
    case DefectKind::PointIdOutOfRange: return "point id out of range";
    case DefectKind::InvertedTet: return "inverted tet";
    case DefectKind::FlatTet: return "flat tet";
    case DefectKind::DuplicateTet: return "duplicated tet";
    case DefectKind::NonManifoldFace: return "face shared by more than two tets";
    case DefectKind::SameOrientationFace: return "two tets on the same side of their common face";
    case DefectKind::FlippedBoundaryFace: return "boundary face oriented into the mesh";
    case DefectKind::BoundaryNotOnMesh: return "boundary face not on the mesh boundary";
    case DefectKind::UnlistedBoundaryFace: return "hole: face of one tet not on the boundary";
    case DefectKind::SurfaceFacetMissing: return "surface facet missing from the mesh boundary";
    case DefectKind::ExtraBoundaryFace: return "mesh boundary face not on the surface";
    case DefectKind::SurfacePointMissing: return "surface point missing from the mesh";
    case DefectKind::DuplicatePoint: return "duplicated point";
    case DefectKind::UnusedPoint: return "unused point";
    case DefectKind::VolumeMismatch: return "volume not conserved";
    case DefectKind::OverlappingTets: return "overlapping tets";
    case DefectKind::NoTets: return "no tets";
  }
  return "?";
}

bool ValidationReport::valid() const { return defect_count() == 0; }

std::size_t ValidationReport::defect_count() const {
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  return total;
}

std::string ValidationReport::summary() const {
  std::string out;
  for (int k = 0; k < kDefectKindCount; ++k) {
    if (counts[k] > 0) out += fmt::format("  {:>8}  {}\n", counts[k], to_string(static_cast<DefectKind>(k)));
  }
  for (const Defect& d : defects) out += "  " + d.message + "\n";
  return out;
}

namespace {

// Counts every defect in the report and keeps the first max_per_kind of each kind, in `listed`
// (the report's list, or a list appended to it later, to keep the order of separate passes).
class DefectLog {
 public:
  DefectLog(ValidationReport& report, std::size_t max_per_kind)
      : DefectLog(report, max_per_kind, report.defects) {}
  DefectLog(ValidationReport& report, std::size_t max_per_kind, std::vector<Defect>& listed)
      : report_(report), listed_(listed), max_(max_per_kind) {}
  template <typename... Args>
  void add(DefectKind kind, std::int64_t element, std::int64_t other, fmt::format_string<Args...> format,
           Args&&... args) {
    std::size_t& count = report_.counts[static_cast<int>(kind)];
    if (count++ < max_) {
      listed_.push_back({kind, element, other, fmt::format(format, std::forward<Args>(args)...)});
    }
  }
  std::size_t max_per_kind() const { return max_; }

 private:
  ValidationReport& report_;
  std::vector<Defect>& listed_;
  std::size_t max_;
};

// True when the oriented triangles a and b list the same points in the same cyclic order.
bool same_cyclic_order(const TriangleIds& a, const TriangleIds& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

std::string format_point(const Vec3& p) { return fmt::format("({:.9g}, {:.9g}, {:.9g})", p.x, p.y, p.z); }

// Bit pattern of a point, for exact matching of coordinates between meshes (-0.0 == 0.0).
std::array<std::uint64_t, 3> point_bits(const Vec3& p) {
  std::array<std::uint64_t, 3> bits{};
  for (int i = 0; i < 3; ++i) {
    const double value = p[i] == 0.0 ? 0.0 : p[i];
    std::memcpy(&bits[i], &value, sizeof(double));
  }
  return bits;
}

struct PointBitsHash {
  std::size_t operator()(const std::array<std::uint64_t, 3>& b) const {
    std::uint64_t h = b[0] * 0x9E3779B97F4A7C15ull;
    h ^= b[1] + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h ^= b[2] + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

bool ids_in_range(const TetMesh& mesh, DefectLog& log) {
  const auto n = mesh.points.size();
  bool ok = true;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t])
      if (v >= n) {
        log.add(DefectKind::PointIdOutOfRange, static_cast<std::int64_t>(t), -1,
                "tet {} refers to point {} but the mesh has {} points", t, v, n);
        ok = false;
      }
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f)
    for (Index v : mesh.boundary[f])
      if (v >= n) {
        log.add(DefectKind::PointIdOutOfRange, static_cast<std::int64_t>(f), -1,
                "boundary face {} refers to point {} but the mesh has {} points", f, v, n);
        ok = false;
      }
  return ok;
}

void check_orientation(const TetMesh& mesh, DefectLog& log, ValidationReport& report) {
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(static_cast<Index>(t));
    const Orientation o = orient3d(c[0], c[1], c[2], c[3]);
    if (o == Orientation::Negative) {
      log.add(DefectKind::InvertedTet, static_cast<std::int64_t>(t), -1, "tet {} is inverted (negative volume) at {}",
              t, format_point(c[0]));
    } else if (o == Orientation::Zero) {
      log.add(DefectKind::FlatTet, static_cast<std::int64_t>(t), -1, "tet {} is flat (zero volume) at {}", t,
              format_point(c[0]));
    }
    report.tet_volume += tet_volume(c[0], c[1], c[2], c[3]);
  }
}

// The local index of the face of `tet` opposite its largest point (the first, if repeated):
// the face every copy of a duplicated tet shares, whatever the order of its points.
int face_opposite_largest(const TetIds& tet) {
  int at = 0;
  for (int i = 1; i < 4; ++i)
    if (tet[i] > tet[at]) at = i;
  return at;
}

// The tets of `entries` that list this face as face_opposite_largest, as (largest point, tet),
// sorted: copies of one tet are adjacent, in the order of a global sort of sorted tets.
void find_duplicate_tets(const TetMesh& mesh, std::span<const Index> entries,
                         std::vector<std::pair<Index, Index>>& scratch, DefectLog& log) {
  scratch.clear();
  for (Index e : entries) {
    const TetIds& tet = mesh.tets[e / 4];
    const int opposite = face_opposite_largest(tet);
    if (static_cast<int>(e % 4) == opposite) scratch.push_back({tet[opposite], e / 4});
  }
  std::sort(scratch.begin(), scratch.end());
  for (std::size_t i = 1; i < scratch.size(); ++i)
    if (scratch[i].first == scratch[i - 1].first)
      log.add(DefectKind::DuplicateTet, scratch[i].second, scratch[i - 1].second, "tet {} duplicates tet {}",
              scratch[i].second, scratch[i - 1].second);
}

// Checks 3 and 4 in one walk over the faces (for_each_face: ~8 bytes per tet, no face records);
// returns the faces used by exactly one tet, oriented out of the mesh. Duplicated tets are found
// on the face opposite their largest point, which all copies share. The face defects go to a
// second list appended after the walk, so the defects keep the order of separate passes (all
// duplicates first, each kind in sorted key order).
std::vector<TriangleIds> check_faces(const TetMesh& mesh, DefectLog& log, ValidationReport& report) {
  std::vector<Defect> face_defects;
  DefectLog face_log(report, log.max_per_kind(), face_defects);
  std::vector<TriangleIds> one_tet_faces;
  std::vector<std::pair<Index, Index>> scratch;
  for_each_face(mesh, [&](const FaceKey& key, std::span<const Index> entry) {
    const std::size_t degree = entry.size();
    if (degree == 1) {
      one_tet_faces.push_back(tet_face(mesh.tets[entry[0] / 4], static_cast<int>(entry[0] % 4)));
    } else if (degree == 2) {
      ++report.interior_faces;
      const TetIds& first = mesh.tets[entry[0] / 4];
      const TetIds& second = mesh.tets[entry[1] / 4];
      // Two tets on one face are copies only if their opposite points are the same too.
      if (first[entry[0] % 4] == second[entry[1] % 4]) find_duplicate_tets(mesh, entry, scratch, log);
      const TriangleIds a = tet_face(first, static_cast<int>(entry[0] % 4));
      const TriangleIds b = tet_face(second, static_cast<int>(entry[1] % 4));
      if (same_cyclic_order(a, b))
        face_log.add(DefectKind::SameOrientationFace, entry[0] / 4, entry[1] / 4,
                     "tets {} and {} lie on the same side of their common face ({}, {}, {})", entry[0] / 4,
                     entry[1] / 4, key[0], key[1], key[2]);
    } else {
      find_duplicate_tets(mesh, entry, scratch, log);
      face_log.add(DefectKind::NonManifoldFace, entry[0] / 4, entry[1] / 4,
                   "face ({}, {}, {}) is shared by {} tets (first {}, {})", key[0], key[1], key[2], degree,
                   entry[0] / 4, entry[1] / 4);
    }
  });
  for (Defect& d : face_defects) report.defects.push_back(std::move(d));
  report.boundary_faces = one_tet_faces.size();
  if (mesh.boundary.empty()) return one_tet_faces;

  // The stored boundary must be exactly the one-tet faces, with the same orientation.
  std::vector<std::pair<FaceKey, Index>> stored(mesh.boundary.size());
  for (Index f = 0; f < mesh.boundary.size(); ++f) stored[f] = {face_key(mesh.boundary[f]), f};
  std::sort(stored.begin(), stored.end());
  std::vector<std::pair<FaceKey, Index>> open(one_tet_faces.size());
  for (Index f = 0; f < one_tet_faces.size(); ++f) open[f] = {face_key(one_tet_faces[f]), f};
  std::sort(open.begin(), open.end());
  std::size_t i = 0, j = 0;
  while (i < stored.size() || j < open.size()) {
    if (j == open.size() || (i < stored.size() && stored[i].first < open[j].first)) {
      const Index f = stored[i++].second;
      log.add(DefectKind::BoundaryNotOnMesh, f, -1, "boundary face {} ({}, {}, {}) is not a face of exactly one tet",
              f, mesh.boundary[f][0], mesh.boundary[f][1], mesh.boundary[f][2]);
    } else if (i == stored.size() || open[j].first < stored[i].first) {
      const TriangleIds& face = one_tet_faces[open[j++].second];
      log.add(DefectKind::UnlistedBoundaryFace, -1, -1,
              "hole: face ({}, {}, {}) at {} belongs to one tet but is not a boundary face", face[0], face[1], face[2],
              format_point(mesh.points[face[0]]));
    } else {
      const Index f = stored[i++].second;
      if (!same_cyclic_order(mesh.boundary[f], one_tet_faces[open[j++].second]))
        log.add(DefectKind::FlippedBoundaryFace, f, -1, "boundary face {} ({}, {}, {}) is oriented into the mesh", f,
                mesh.boundary[f][0], mesh.boundary[f][1], mesh.boundary[f][2]);
    }
  }
  return one_tet_faces;
}

// Check 5: the given surface's facets are exactly the mesh boundary faces.
// Matches each unmatched surface point to the nearest mesh point within `tolerance` (absolute),
// through a hash of cells of that size: for files written by other tools with fewer digits.
void match_within(const std::vector<Vec3>& mesh_points, const std::vector<Vec3>& surface_points, double tolerance,
                  std::vector<Index>& to_mesh) {
  using Cell = std::array<std::int64_t, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return static_cast<std::size_t>((c[0] * 73856093) ^ (c[1] * 19349663) ^ (c[2] * 83492791));
    }
  };
  const auto cell_of = [tolerance](const Vec3& p) {
    return Cell{static_cast<std::int64_t>(std::floor(p.x / tolerance)), static_cast<std::int64_t>(std::floor(p.y / tolerance)),
                static_cast<std::int64_t>(std::floor(p.z / tolerance))};
  };
  std::unordered_map<Cell, std::vector<Index>, CellHash> cells;
  for (Index p = 0; p < mesh_points.size(); ++p) cells[cell_of(mesh_points[p])].push_back(p);
  for (Index p = 0; p < surface_points.size(); ++p) {
    if (to_mesh[p] != kNoPoint) continue;
    const Cell c = cell_of(surface_points[p]);
    double best = tolerance * tolerance;
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (Index q : it->second) {
            const double d2 = squared_distance(mesh_points[q], surface_points[p]);
            if (d2 <= best) best = d2, to_mesh[p] = q;
          }
        }
  }
}

void check_against_surface(const TetMesh& mesh, const SurfaceMesh& surface,
                           const std::vector<TriangleIds>& one_tet_faces, double match_tolerance, DefectLog& log) {
  std::unordered_map<std::array<std::uint64_t, 3>, Index, PointBitsHash> by_bits;
  by_bits.reserve(mesh.points.size());
  for (Index p = 0; p < mesh.points.size(); ++p) by_bits.emplace(point_bits(mesh.points[p]), p);
  std::vector<Index> to_mesh(surface.points.size(), kNoPoint);
  bool all_found = true;
  for (Index p = 0; p < surface.points.size(); ++p) {
    const auto it = by_bits.find(point_bits(surface.points[p]));
    if (it != by_bits.end()) to_mesh[p] = it->second;
    all_found = all_found && it != by_bits.end();
  }
  if (!all_found && match_tolerance > 0.0) match_within(mesh.points, surface.points, match_tolerance, to_mesh);
  std::vector<FaceKey> surface_keys;
  surface_keys.reserve(surface.triangles.size());
  for (Index f = 0; f < surface.triangles.size(); ++f) {
    const TriangleIds& tri = surface.triangles[f];
    bool mapped = true;
    for (Index v : tri) {
      if (to_mesh[v] == kNoPoint) {
        mapped = false;
        log.add(DefectKind::SurfacePointMissing, v, f, "surface point {} {} (of facet {}) is not a mesh point", v,
                format_point(surface.points[v]), f);
      }
    }
    if (mapped) surface_keys.push_back(face_key({to_mesh[tri[0]], to_mesh[tri[1]], to_mesh[tri[2]]}));
  }
  std::sort(surface_keys.begin(), surface_keys.end());
  surface_keys.erase(std::unique(surface_keys.begin(), surface_keys.end()), surface_keys.end());
  std::vector<FaceKey> mesh_keys;
  mesh_keys.reserve(one_tet_faces.size());
  for (const TriangleIds& f : one_tet_faces) mesh_keys.push_back(face_key(f));
  std::sort(mesh_keys.begin(), mesh_keys.end());
  std::vector<FaceKey> missing, extra;
  std::set_difference(surface_keys.begin(), surface_keys.end(), mesh_keys.begin(), mesh_keys.end(),
                      std::back_inserter(missing));
  std::set_difference(mesh_keys.begin(), mesh_keys.end(), surface_keys.begin(), surface_keys.end(),
                      std::back_inserter(extra));
  for (const FaceKey& k : missing)
    log.add(DefectKind::SurfaceFacetMissing, -1, -1, "surface facet at {} {} {} is not a boundary face of the mesh",
            format_point(mesh.points[k[0]]), format_point(mesh.points[k[1]]), format_point(mesh.points[k[2]]));
  for (const FaceKey& k : extra)
    log.add(DefectKind::ExtraBoundaryFace, -1, -1, "mesh boundary face ({}, {}, {}) at {} is not a surface facet", k[0],
            k[1], k[2], format_point(mesh.points[k[0]]));
}

void check_points(const TetMesh& mesh, DefectLog& log) {
  std::vector<bool> used(mesh.points.size(), false);
  for (const TetIds& t : mesh.tets)
    for (Index v : t) used[v] = true;
  for (Index p = 0; p < mesh.points.size(); ++p)
    if (!used[p]) log.add(DefectKind::UnusedPoint, p, -1, "point {} {} is used by no tet", p, format_point(mesh.points[p]));
  std::vector<std::pair<std::array<std::uint64_t, 3>, Index>> keys(mesh.points.size());
  for (Index p = 0; p < mesh.points.size(); ++p) keys[p] = {point_bits(mesh.points[p]), p};
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      log.add(DefectKind::DuplicatePoint, keys[i].second, keys[i - 1].second, "point {} duplicates point {} at {}",
              keys[i].second, keys[i - 1].second, format_point(mesh.points[keys[i].second]));
}

double boundary_enclosed_volume(const TetMesh& mesh, const std::vector<TriangleIds>& faces) {
  SurfaceMesh shell;
  shell.points = mesh.points;
  shell.triangles = faces;
  return enclosed_volume(shell);
}

}  // namespace

ValidationReport validate_mesh(const TetMesh& mesh, const SurfaceMesh* surface, const ValidateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ValidationReport report;
  DefectLog log(report, options.max_defects_per_kind);
  const auto finish = [&] {
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  };
  if (mesh.tets.empty()) {
    log.add(DefectKind::NoTets, -1, -1, "the mesh has no tets ({} points, {} boundary faces)", mesh.points.size(),
            mesh.boundary.size());
    return finish();
  }
  if (!ids_in_range(mesh, log)) return finish();  // nothing else can be looked at safely

  check_orientation(mesh, log, report);
  const std::vector<TriangleIds> one_tet_faces = check_faces(mesh, log, report);
  if (surface != nullptr) {
    Box3 box;
    for (const Vec3& p : mesh.points) box.add(p);
    check_against_surface(mesh, *surface, one_tet_faces, options.surface_match_tolerance_rel * box.diagonal(), log);
  }
  check_points(mesh, log);

  report.boundary_volume = boundary_enclosed_volume(mesh, one_tet_faces);
  const double scale = std::max(std::abs(report.boundary_volume), std::abs(report.tet_volume));
  const double tolerance = options.volume_tolerance_rel * scale;
  if (std::abs(report.tet_volume - report.boundary_volume) > tolerance)
    log.add(DefectKind::VolumeMismatch, -1, -1, "tet volumes sum to {:.12g} but the boundary encloses {:.12g}",
            report.tet_volume, report.boundary_volume);
  if (options.check_overlaps) {
    report.overlaps_checked = true;
    report.overlap_pairs_tested = detail::find_overlapping_tets(mesh, [&](Index t, Index u) {
      log.add(DefectKind::OverlappingTets, t, u, "tets {} and {} overlap near {}", t, u,
              format_point(mesh.points[mesh.tets[t][0]]));
    });
  }
  return finish();
}

}  // namespace tetfront
