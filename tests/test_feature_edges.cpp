// Feature edges (mesh/feature_edges.h): found by the turn of the normals,
// their ends pinned, and every one of them an edge of the remeshed output.
#include <catch2/catch.hpp>

#include <set>
#include <tuple>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "generate/jitter.h"
#include "generate/subdivide.h"
#include "kernels/edge_flip.h"
#include "mesh/corner_mesh.h"
#include "mesh/feature_edges.h"
#include "quality/contract_check.h"
#include "test_support.h"

using namespace ninety;

namespace {

using Point = std::tuple<double, double, double>;
using Segment = std::pair<Point, Point>;

Point point_of(const FlatMesh& m, int32_t v) { return {m.x[v], m.y[v], m.z[v]}; }
Segment segment(Point a, Point b) { return a < b ? Segment{a, b} : Segment{b, a}; }

// Every edge of a mesh, as the segment between its ends' positions.
std::set<Segment> edges_of(const FlatMesh& m) {
  std::set<Segment> edges;
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      edges.insert(segment(point_of(m, m.faces[3 * f + k]), point_of(m, m.faces[3 * f + (k + 1) % 3])));
  return edges;
}

// A scan-like box: the unit cube subdivided, its vertices jittered, so that
// it has obtuse triangles along its twelve creases.
FlatMesh jittered_box() {
  FlatMesh box = generate::subdivide_midpoint(test::unit_cube(), 4);
  generate::jitter_vertices(box, 0.3, 7);
  return box;
}

// The remeshed box with the given feature angle, its report in `report`.
FlatMesh remeshed_box(double feature_angle, RemeshReport& report, bool& pinned_any) {
  RemeshOptions options;
  options.quiet = true;
  options.feature_angle = feature_angle;
  Remesher remesher(jittered_box(), options);
  FixedSchedule schedule;
  report = remesher.run(schedule);
  pinned_any = !remesher.mesh().pinned.empty();
  return remesher.result();
}

}  // namespace

TEST_CASE("feature edges: the twelve creases of a cube at 60 degrees, none at 180 or above the turn") {
  const CornerMesh cube = CornerMesh::from_flat(test::unit_cube());
  CHECK(feature_edges(cube, 60.0).size() == 12);
  CHECK(feature_edges(cube, 89.0).size() == 12);
  CHECK(feature_edges(cube, 91.0).empty());
  CHECK(feature_edges(cube, 180.0).empty());
}

TEST_CASE("feature edges: their ends are pinned and the edges kept, pins made before stay") {
  CornerMesh cube = CornerMesh::from_flat(test::unit_cube());
  cube.pinned.assign(8, 0);
  cube.pinned[0] = CornerMesh::kPinnedByRepair;
  const FeatureSummary found = keep_feature_edges(cube, 60.0);
  CHECK(found.edges == 12);
  CHECK(found.vertices == 8);
  REQUIRE(cube.pinned.size() == 8);
  CHECK(cube.pinned[0] == CornerMesh::kPinnedByRepair);
  for (int v = 1; v < 8; ++v) CHECK(cube.pinned[v] == CornerMesh::kPinnedOnFeature);
  // Vertex = x + 2y + 4z: 0-1 is a crease, 0-3 a face diagonal.
  CHECK(cube.edge_is_kept(0, 1));
  CHECK(cube.edge_is_kept(1, 0));
  CHECK_FALSE(cube.edge_is_kept(0, 3));

  CornerMesh plain = CornerMesh::from_flat(test::unit_cube());
  CHECK(keep_feature_edges(plain, 180.0).edges == 0);
  CHECK(plain.pinned.empty());
  CHECK(plain.kept_edges.empty());
}

TEST_CASE("kept edges: between two vertices pinned by the repair every edge stays, a feature's only its own") {
  CornerMesh cube = CornerMesh::from_flat(test::unit_cube());
  cube.pinned.assign(8, CornerMesh::kPinnedByRepair);
  CHECK(cube.edge_is_kept(0, 3));
  cube.pinned[3] = CornerMesh::kPinnedOnFeature;
  CHECK_FALSE(cube.edge_is_kept(0, 3));
  cube.pinned[3] = 0;
  CHECK_FALSE(cube.edge_is_kept(0, 3));
  CHECK(cube.edge_is_kept(0, 1));
}

TEST_CASE("remesh with features: every input feature edge is an edge of the output, the lines exact") {
  const FlatMesh input = jittered_box();
  const CornerMesh corners = CornerMesh::from_flat(input);
  const auto features = feature_edges(corners, 60.0);
  REQUIRE(features.size() >= 12 * 16);  // each crease cut into 16 by the subdivision

  RemeshReport report;
  bool pinned_any = false;
  const FlatMesh output = remeshed_box(60.0, report, pinned_any);
  CHECK(pinned_any);
  CHECK(report.feature_edges == static_cast<int64_t>(features.size()));
  CHECK(report.in.obtuse > 0);

  const std::set<Segment> out_edges = edges_of(output);
  for (const auto& [a, b] : features) {
    INFO("feature edge " << a << "-" << b);
    CHECK(out_edges.count(segment(point_of(input, a), point_of(input, b))) == 1);
  }
  const ContractCheck check = check_contract(input, output);
  CHECK(check.feature_edges == static_cast<int64_t>(features.size()));
  CHECK(check.max_feature_distance < 1e-12);
  INFO(report.in.obtuse << " obtuse -> " << report.out.obtuse);
  CHECK(report.out.obtuse < report.in.obtuse / 20);
}

TEST_CASE("remesh without features (the default): nothing pinned, no feature reported") {
  RemeshReport report;
  bool pinned_any = true;
  remeshed_box(180.0, report, pinned_any);
  CHECK(report.feature_edges == 0);
  CHECK(report.feature_vertices == 0);
  CHECK_FALSE(pinned_any);
}

TEST_CASE("flip: never joins two vertices the repair will weld, may join two feature vertices") {
  // A rhombus cut along its long diagonal a-b, the flip to w-d fixing both
  // triangles; two more vertices beyond a and b give those three triangles
  // after the flip.
  FlatMesh rhombus = test::rhombus(true);  // a, w, b, d
  rhombus.add_vertex(-1, 0, 0);
  rhombus.add_vertex(3, 0, 0);
  rhombus.add_face(4, 1, 0);
  rhombus.add_face(4, 0, 3);
  rhombus.add_face(2, 1, 5);
  rhombus.add_face(2, 5, 3);
  AngleBounds bounds;
  bounds.finalize();
  const int32_t corner_at_w = 1;
  for (uint8_t pin : {uint8_t{0}, CornerMesh::kPinnedOnFeature, CornerMesh::kPinnedByRepair}) {
    INFO("pin kind " << int(pin));
    CornerMesh mesh = CornerMesh::from_flat(rhombus);
    mesh.pinned = {0, pin, 0, pin, 0, 0};
    FlipRecord record;
    const bool flipped = flip_edge(mesh, corner_at_w, bounds, record);
    CHECK(flipped == (pin != CornerMesh::kPinnedByRepair));
    CHECK(mesh.joined(1, 3) == flipped);
  }
}
