// Determinism: the same input, options and seed give a byte-identical output
// file with 1, 2 and 8 threads, on several meshes (the patches of a pass run
// in parallel; their selection, slots and random streams do not depend on
// the thread count).
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "generate/open_surfaces.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "test_support.h"

using namespace ninety;

namespace {

std::string remesh_to_bytes(const FlatMesh& input, int threads, uint64_t seed, const std::string& dir) {
  RemeshOptions options;
  options.quiet = true;
  options.threads = threads;
  options.seed = seed;
  options.max_passes = 8;
  Remesher remesher(input, options);
  FixedSchedule schedule;
  remesher.run(schedule);
  const std::string path = dir + "/out" + std::to_string(threads) + ".obj";
  write_mesh(path, remesher.result());
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void same_with_any_thread_count(const FlatMesh& input, uint64_t seed) {
  const auto dir = test::fresh_temp_dir("det");
  const std::string one = remesh_to_bytes(input, 1, seed, dir.string());
  CHECK(one == remesh_to_bytes(input, 2, seed, dir.string()));
  CHECK(one == remesh_to_bytes(input, 8, seed, dir.string()));
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("determinism: byte-identical output with 1, 2 and 8 threads", "[determinism]") {
  SECTION("dr_femur") { same_with_any_thread_count(read_mesh(test::bundled("dr_femur.obj")), 3); }
  SECTION("homer") { same_with_any_thread_count(read_mesh(test::bundled("mps_nonuniform_homer.obj")), 4); }
  SECTION("marching-cubes torus") { same_with_any_thread_count(generate::isosurface(generate::Shape::Torus, 28, 1), 5); }
  SECTION("planar with holes") { same_with_any_thread_count(generate::planar_polygon_with_holes(0.06, 1), 6); }
}

TEST_CASE("determinism: another seed gives another mesh", "[determinism]") {
  const FlatMesh input = read_mesh(test::bundled("dr_femur.obj"));
  const auto dir = test::fresh_temp_dir("seed");
  CHECK(remesh_to_bytes(input, 2, 1, dir.string()) != remesh_to_bytes(input, 2, 2, dir.string()));
  std::filesystem::remove_all(dir);
}
