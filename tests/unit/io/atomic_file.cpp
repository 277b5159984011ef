#include "io/atomic_file.hpp"

#include <catch2/catch.hpp>
#include <csignal>
#include <sys/resource.h>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/hash.hpp"
#include "io/write_mesh.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {
std::string content(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("AtomicFile: commit replaces the target, no temporary left", "[io]") {
  test::TempFolder dir("atomic_commit");
  const auto target = dir / "out.txt";
  std::ofstream(target) << "old";
  {
    AtomicFile file(target);
    file.write("new content");
    CHECK(content(target) == "old");  // not visible before commit
    CHECK(std::filesystem::exists(file.temporary()));
    CHECK(file.temporary().parent_path() == target.parent_path());
    CHECK(file.temporary().filename().string().rfind(".out.txt.tmp.", 0) == 0);
    file.commit();
  }
  CHECK(content(target) == "new content");
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("AtomicFile: a writer that throws leaves the old target and no temporary", "[io]") {
  test::TempFolder dir("atomic_throw");
  const auto target = dir / "out.txt";
  std::ofstream(target) << "old";
  auto failing_writer = [&] {
    AtomicFile file(target);
    file.write(std::string(3 << 20, 'x'));  // more than the buffer: some bytes reach the disk
    throw std::runtime_error("writer failed half way");
  };
  CHECK_THROWS_WITH(failing_writer(), "writer failed half way");
  CHECK(content(target) == "old");
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});

  // Without an existing target: no file at all afterwards.
  const auto fresh = dir / "fresh.txt";
  {
    AtomicFile file(fresh);
    file.write("abandoned");
  }
  CHECK_FALSE(std::filesystem::exists(fresh));
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("AtomicFile: a missing folder is a WriteError naming the file", "[io]") {
  test::TempFolder dir("atomic_missing");
  const auto target = dir / "no_such_folder" / "out.msh";
  try {
    AtomicFile file(target);
    FAIL("expected WriteError");
  } catch (const WriteError& e) {
    CHECK(e.where().file == target.string());
    CHECK_THAT(e.what(), Catch::Contains("does not exist"));
  }
  // Through a writer: the same error type, an InputError.
  CHECK_THROWS_AS(write_tet_mesh(test::make_box_mesh(1, 1, 1), target, MeshFormat::Msh22), InputError);
}

TEST_CASE("AtomicFile: a full disk is a WriteError and leaves nothing behind", "[io]") {
  // A file size limit (RLIMIT_FSIZE) makes write(2) fail with EFBIG, as a full disk fails
  // with ENOSPC: the same code path. SIGXFSZ is ignored meanwhile so the process survives.
  test::TempFolder dir("atomic_full");
  const auto target = dir / "out.txt";
  std::ofstream(target) << "old";
  rlimit saved{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
  auto* previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 1 << 20;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  bool threw = false;
  std::string message;
  try {
    AtomicFile file(target);
    for (int k = 0; k < 4; ++k) file.write(std::string(1 << 20, 'x'));
    file.commit();
  } catch (const WriteError& e) {
    threw = true;
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous_handler);
  CHECK(threw);
  CHECK_THAT(message, Catch::Contains(target.string()) && Catch::Contains("cannot write"));
  CHECK(content(target) == "old");
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("commit_all: TetGen's three files appear together or not at all", "[io]") {
  test::TempFolder dir("atomic_group");
  const TetMesh mesh = test::make_box_mesh(2, 1, 1);
  write_tet_mesh(mesh, dir / "box", MeshFormat::TetGen);
  CHECK(dir.entries() == std::vector<std::string>{"box.ele", "box.face", "box.node"});
  // A second writer whose .face cannot be created (a folder of that name): no file changes.
  test::TempFolder dir2("atomic_group2");
  std::filesystem::create_directory(dir2 / "box.face");
  CHECK_THROWS_AS(write_tet_mesh(mesh, dir2 / "box.node", MeshFormat::TetGen), WriteError);
  CHECK(dir2.entries() == std::vector<std::string>{"box.face"});
}

TEST_CASE("AtomicFile: content_hash is the FNV-1a 64 of the published bytes, without reading them", "[io]") {
  test::TempFolder dir("atomic_hash");
  const auto target = dir / "out.bin";
  std::string expected;
  {
    AtomicFile file(target);
    CHECK(file.content_hash() == kFnvOffset);
    // Small writes through the buffer, a block larger than the buffer, and bytes of every value.
    for (int i = 0; i < 1000; ++i) {
      const std::string line = fmt::format("line {}\n", i);
      file.write(line);
      expected += line;
    }
    std::string block(3 << 20, '\0');
    for (std::size_t i = 0; i < block.size(); ++i) block[i] = static_cast<char>(i * 7 % 256);
    file.write(block);
    expected += block;
    CHECK_THROWS_AS(written_file(file), InternalError);  // not committed yet
    file.commit();
    const WrittenFile record = written_file(file);
    CHECK(record.path == target);
    CHECK(record.bytes == expected.size());
    CHECK(record.fnv1a64 == fnv1a64(expected));
    CHECK(record.fnv1a64 == file.content_hash());
  }
  CHECK(content(target) == expected);
  CHECK(file_fnv1a64(target) == fnv1a64_hex_digits(fnv1a64(expected)));
}

TEST_CASE("write_tet_mesh: the files it returns, with sizes and hashes equal to the files' own", "[io]") {
  test::TempFolder dir("written_files");
  const TetMesh mesh = test::make_box_mesh(3, 2, 2);
  const std::pair<const char*, MeshFormat> cases[] = {{"m.msh", MeshFormat::Msh22}, {"m4.msh", MeshFormat::Msh41},
                                                      {"m.vtu", MeshFormat::Vtu},   {"m.mesh", MeshFormat::Medit},
                                                      {"t.node", MeshFormat::TetGen}};
  for (const auto& [name, format] : cases) {
    const std::vector<WrittenFile> written = write_tet_mesh(mesh, dir / name, format);
    REQUIRE(written.size() == (format == MeshFormat::TetGen ? 3u : 1u));
    for (const WrittenFile& w : written) {
      INFO(w.path.string());
      CHECK(std::filesystem::exists(w.path));
      CHECK(w.bytes == std::filesystem::file_size(w.path));
      CHECK(w.fnv1a64_hex() == file_fnv1a64(w.path));
    }
  }
  CHECK(dir.entries() == std::vector<std::string>{"m.mesh", "m.msh", "m.vtu", "m4.msh", "t.ele", "t.face", "t.node"});
  const WrittenFile points = write_points_vtu(mesh.points, {}, "", dir / "p.vtu");
  CHECK(points.fnv1a64_hex() == file_fnv1a64(dir / "p.vtu"));
}
