// Throughput of the writers and readers on a ~1M-tet mesh. Hidden ([.bench]): run it by hand
// in a Release build with  test_io "[.bench]"  ; it prints seconds per format.
#include <catch2/catch.hpp>
#include <chrono>
#include <ctime>
#include <cstdio>

#include "io/read_mesh.hpp"
#include "io/write_mesh.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

TEST_CASE("bench: write and read a million-tet mesh in every format", "[.bench][io]") {
  using Clock = std::chrono::steady_clock;
  const TetMesh mesh = test::make_box_mesh(55, 55, 55, 0.01);
  std::printf("mesh: %zu points, %zu tets, %zu boundary triangles\n", mesh.points.size(), mesh.tets.size(), mesh.boundary.size());
  test::TempFolder dir("bench");
  const std::pair<MeshFormat, const char*> cases[] = {{MeshFormat::Msh22, "b22.msh"}, {MeshFormat::Msh41, "b41.msh"},
                                                      {MeshFormat::Vtu, "b.vtu"},     {MeshFormat::Medit, "b.mesh"},
                                                      {MeshFormat::TetGen, "b.node"}};
  for (const auto& [format, name] : cases) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    write_tet_mesh(mesh, dir / name, format);
    const auto t1 = Clock::now();
    const std::clock_t c1 = std::clock();
    const TetMesh back = read_tet_mesh(dir / name);
    const auto t2 = Clock::now();
    const std::clock_t c2 = std::clock();
    CHECK(back.tets == mesh.tets);
    CHECK(back.points == mesh.points);
    auto cpu = [](std::clock_t a, std::clock_t b) { return static_cast<double>(b - a) / CLOCKS_PER_SEC; };
    std::printf("%-8s write %5.2f s (cpu %5.2f)  read %5.2f s (cpu %5.2f)  %.0f MB\n", name,
                std::chrono::duration<double>(t1 - t0).count(), cpu(c0, c1), std::chrono::duration<double>(t2 - t1).count(),
                cpu(c1, c2),
                static_cast<double>(std::filesystem::file_size(dir / name)) / 1e6);
  }
}
