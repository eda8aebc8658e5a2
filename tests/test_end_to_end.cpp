// End-to-end: remesh real meshes, write the result to a file, read it back
// and verify the whole quality contract on what was written: no angle above
// 90 degrees (1e-9 tolerance), none below the input's minimum, every vertex
// on the input surface, the same topology, vertex count within 5%.
#include <catch2/catch.hpp>
#include <filesystem>

#include "engine/remesher.h"
#include "generate/implicit_shapes.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "quality/contract_check.h"
#include "quality/mesh_validation.h"
#include "rl/schedule_factory.h"
#include "test_support.h"

using namespace ninety;

namespace {

void remesh_and_check(const std::string& path, const std::string& extension, uint64_t seed = 1) {
  const FlatMesh input = read_mesh(path);
  validate_mesh(input, path);
  RemeshOptions options;
  options.seed = seed;
  options.quiet = true;
  Remesher remesher(input, options);
  // The passes keep the bad set incrementally: it must match a full count.
  int untracked = 0;
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) {
    untracked += pass.obtuse_after != remesher.count_bad();
  };
  FixedSchedule schedule;
  const RemeshReport report = remesher.run(schedule);
  CHECK(untracked == 0);
  INFO(path << ": " << report.in.obtuse << " obtuse -> " << report.out.obtuse << " in " << report.passes
            << " passes (" << report.stop_reason << ")");
  CHECK(report.out.obtuse == 0);
  CHECK(report.stop_reason == "non-obtuse");

  const auto dir = test::fresh_temp_dir("e2e");
  const std::string out = (dir / ("out" + extension)).string();
  write_mesh(out, remesher.result());
  const FlatMesh written = read_mesh(out);
  const ContractCheck check = check_contract(input, written);
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
  CHECK(check.max_angle <= 90.0 + 1e-9);
  CHECK(check.vertex_ratio > 0.95);
  CHECK(check.vertex_ratio < 1.05);
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("e2e: bundled meshes reach zero obtuse and the written file keeps the contract", "[e2e]") {
  for (const char* name : {"fd_femur.obj", "dr_femur.obj", "mps_nonuniform_homer.obj", "fd_elephant.obj"}) {
    SECTION(name) { remesh_and_check(test::bundled(name), ".obj"); }
  }
}

TEST_CASE("e2e: written as binary PLY and OFF the contract holds too", "[e2e]") {
  remesh_and_check(test::bundled("dr_femur.obj"), ".ply");
  remesh_and_check(test::bundled("fd_femur.obj"), ".off");
}

TEST_CASE("e2e: dataset meshes (../shared/data/meshimp)", "[e2e][dataset]") {
  const char* names[] = {"cvt_davidhead.obj", "dr_hip.obj",           "dr_kiss.obj", "fd_kiss.obj",
                         "mps_uniform_bunny.obj", "mps_uniform_fertility.obj", "gargoyle.obj"};
  for (const char* name : names) {
    const std::string path = test::dataset(name);
    if (!test::exists(path)) {
      WARN("skipping " << name << ": " << path << " is not there (no ../shared beside this checkout)");
      continue;
    }
    SECTION(name) { remesh_and_check(path, ".obj"); }
  }
}

namespace {
// A mesh of ../shared/data/real with the CLI's defaults (the hybrid
// schedule) to zero obtuse, the contract checked on the file as written.
void real_mesh_reaches_zero(const std::string& name) {
  const std::string path = std::string(NINETY_SOURCE_DIR) + "/../shared/data/real/" + name;
  if (!test::exists(path)) {
    WARN("skipping " << name << ": " << path << " is not there (no ../shared beside this checkout)");
    return;
  }
  const FlatMesh input = read_mesh(path);
  RemeshOptions options;
  options.quiet = true;
  Remesher remesher(input, options);
  const auto schedule = rl::make_schedule("hybrid", options.seed);
  const RemeshReport report = remesher.run(*schedule);
  INFO(name << ": " << report.in.obtuse << " obtuse -> " << report.out.obtuse << " in " << report.passes
            << " passes (" << report.stop_reason << ")");
  CHECK(report.out.obtuse == 0);
  CHECK(report.stop_reason == "non-obtuse");
  const auto dir = test::fresh_temp_dir("e2e-real");
  const std::string out = (dir / "out.obj").string();
  write_mesh(out, remesher.result());
  const ContractCheck check = check_contract(input, read_mesh(out));
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
  CHECK(check.max_angle <= 90.0 + 1e-9);
  std::filesystem::remove_all(dir);
}
}  // namespace

TEST_CASE("e2e: real meshes whose last triangles only a wedge injection clears (../shared/data/real)",
          "[e2e][dataset]") {
  // inspired_mesh.obj: an open scan, rows of near-right triangles; a boundary
  // vertex with two triangles whose angles sum to 180.13 degrees kept a
  // 90.13-degree triangle through 100 passes. beast.obj: closed, sculpted,
  // angles down to 0.11 degrees; 5 triangles on thin sharp features (their
  // neighbours turned 90-166 degrees away) kept up to 117.7 degrees.
  SECTION("inspired_mesh.obj") { real_mesh_reaches_zero("inspired_mesh.obj"); }
  SECTION("beast.obj") { real_mesh_reaches_zero("beast.obj"); }
}

TEST_CASE("engine: at the top effort a new triangle may be as sharp as the input is there", "[engine]") {
  // A 30k marching-cubes gyroid clipped to a ball (ninety gen gyroid --size
  // 30000 --seed 3) at engine seed 5, the default schedule: with creases
  // bounded by the effort's 85 degrees or what they were, one triangle kept
  // 103 degrees through 100 passes; with the input's own creases allowed
  // (AngleBounds::input_creases) it goes, and the contract holds.
  RemeshOptions options;
  options.quiet = true;
  options.threads = 1;
  options.seed = 5;
  const FlatMesh input = generate::shape_by_triangle_count(generate::Shape::GyroidBall, 30000, 3);
  Remesher remesher(input, options);
  const auto schedule = rl::make_schedule("hybrid", options.seed);
  const RemeshReport report = remesher.run(*schedule);
  CHECK(report.out.obtuse == 0);
  CHECK(report.passes < 40);
  const ContractCheck check = check_contract(input, remesher.result());
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
}

TEST_CASE("engine: on_progress reports within every pass and ends at the pass's counts", "[e2e]") {
  const FlatMesh input = read_mesh(test::bundled("dr_femur.obj"));
  RemeshOptions options;
  options.quiet = true;
  Remesher remesher(input, options);
  std::vector<PassProgress> seen;  // since the last pass ended
  int passes = 0, mismatched = 0, unordered = 0, silent = 0;
  remesher.on_progress = [&](const PassProgress& p) {
    if (!seen.empty() && (p.attempts < seen.back().attempts || p.successes < seen.back().successes ||
                          p.sweep < seen.back().sweep))
      ++unordered;
    seen.push_back(p);
  };
  remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) {
    ++passes;
    if (seen.empty()) {
      ++silent;
    } else if (seen.back().attempts != pass.counters.attempts || seen.back().successes != pass.counters.successes ||
               seen.back().op != pass.op || seen.back().operator_pass != passes) {
      ++mismatched;
    }
    seen.clear();
  };
  FixedSchedule schedule;
  const RemeshReport report = remesher.run(schedule);
  CHECK(report.out.obtuse == 0);
  CHECK(passes > 1);
  CHECK(silent == 0);
  CHECK(mismatched == 0);
  CHECK(unordered == 0);
}

TEST_CASE("e2e: the clean real meshes reach zero with the contract held (../shared/data/real)", "[e2e][dataset]") {
  for (const char* name : {"rocker-arm.obj", "snail.obj", "horse_quad.obj", "bump-domain.obj", "bumpy.off",
                           "decimated-knight.off", "intersection_quads.off"})
    SECTION(name) { real_mesh_reaches_zero(name); }
}
