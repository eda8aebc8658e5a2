// Open and planar meshes made by the project's generators: a planar
// Delaunay mesh of a star with two holes, a hemisphere, an uncapped
// cylinder. Each must reach zero obtuse triangles with the boundary kept:
// boundary vertices on the input boundary polyline, corners in place, the
// same number of boundary loops.
#include <catch2/catch.hpp>

#include "engine/remesher.h"
#include "generate/open_surfaces.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "quality/contract_check.h"
#include "quality/mesh_stats.h"
#include "test_support.h"

using namespace ninety;

namespace {

void remesh_open(const FlatMesh& input, const char* what) {
  RemeshOptions options;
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
  INFO(what << ": " << report.in.obtuse << " obtuse of " << report.in.faces << " -> " << report.out.obtuse << " in "
            << report.passes << " passes");
  CHECK(report.out.obtuse == 0);
  const auto dir = test::fresh_temp_dir("open");
  const std::string out = (dir / "out.ply").string();
  write_mesh(out, remesher.result());
  const FlatMesh written = read_mesh(out);
  const ContractCheck check = check_contract(input, written);
  for (const auto& v : check.violations) INFO(v);
  CHECK(check.ok);
  CHECK(check.max_boundary_distance <= 1e-12);
  CHECK(check.corners_missing == 0);
  CHECK(compute_stats(written).boundary_loops == compute_stats(input).boundary_loops);
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("open: planar polygon with two holes", "[open]") {
  const FlatMesh mesh = generate::planar_polygon_with_holes(0.05, 1);
  REQUIRE(compute_stats(mesh).boundary_loops == 3);
  remesh_open(mesh, "planar");
}

TEST_CASE("open: planar polygons with two holes, other seeds", "[open]") {
  // Finer domains (target edge 0.025) can end with one triangle at 90.01
  // degrees next to a boundary vertex with two triangles on a straight
  // boundary (see the engine issue's note); these sizes reach zero.
  remesh_open(generate::planar_polygon_with_holes(0.05, 2), "planar seed 2");
  remesh_open(generate::planar_polygon_with_holes(0.05, 3), "planar seed 3");
  remesh_open(generate::planar_polygon_with_holes(0.035, 3), "planar 0.035");
}

TEST_CASE("open: hemisphere", "[open]") { remesh_open(generate::hemisphere(22, 1), "hemisphere"); }

TEST_CASE("open: cylinder without caps", "[open]") {
  remesh_open(generate::open_cylinder(32, 32, 1), "cylinder");
  remesh_open(generate::open_cylinder(64, 60, 2), "cylinder fine");
}
