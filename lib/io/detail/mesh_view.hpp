// The writers' view of a mesh: a tet mesh, or a surface (no tets), as spans over its arrays.
#pragma once

#include <filesystem>
#include <iterator>
#include <span>
#include <vector>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront::io_detail {

struct MeshView {
  std::span<const Vec3> points;
  std::span<const TetIds> tets;
  std::span<const Tag> regions;
  std::span<const TriangleIds> triangles;
  std::span<const Tag> triangle_tags;
  const TagNames* region_names = nullptr;
  const TagNames* boundary_names = nullptr;
};

// Throws InternalError if a tag is < 1, an index out of range or an array length wrong.
void check_view(const MeshView& mesh, const std::filesystem::path& path);

// Sorted distinct tags used by the cells, plus the named ones.
std::vector<Tag> used_tags(std::span<const Tag> tags, const TagNames* names);
// A name fit for a quoted Gmsh name or a comment line: no quotes, no line breaks.
std::string clean_name(const std::string& name);

// Buffered fmt output into an AtomicFile. flush() before committing.
// fmt::appender writes straight into the memory buffer (a std::back_inserter goes through a
// second buffer and a copy: ~2x the instructions for the tet lines). print_compiled takes a
// FMT_COMPILE format, parsed at compile time, for the per-element lines: the same formatters,
// so the same bytes, without parsing the format string again for every line.
class TextSink {
 public:
  explicit TextSink(AtomicFile& file) : file_(file) {}
  template <class... Args>
  void print(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(fmt::appender(buffer_), format, std::forward<Args>(args)...);
    if (buffer_.size() > kFlushBytes) flush();
  }
  template <class CompiledFormat, class... Args>
  void print_compiled(const CompiledFormat& format, const Args&... args) {
    fmt::format_to(fmt::appender(buffer_), format, args...);
    if (buffer_.size() > kFlushBytes) flush();
  }
  void flush() {
    file_.write(buffer_.data(), buffer_.size());
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  AtomicFile& file_;
  fmt::memory_buffer buffer_;
};

// "# tetfront <kind> <tag> <name>" lines for the named tags among `tags` (Medit, TetGen).
void write_name_comments(TextSink& out, std::string_view kind, const std::vector<Tag>& tags, const TagNames* names);

void write_msh22(const MeshView& mesh, AtomicFile& file);
void write_msh41(const MeshView& mesh, AtomicFile& file);
void write_vtu(const MeshView& mesh, AtomicFile& file);
void write_medit(const MeshView& mesh, AtomicFile& file);
// Writes the .node, .ele and .face files of one TetGen mesh (published together by the caller).
void write_tetgen(const MeshView& mesh, AtomicFile& node_file, AtomicFile& ele_file, AtomicFile& face_file);

}  // namespace tetfront::io_detail
