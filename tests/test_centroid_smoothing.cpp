// The centroid smoothing move (kernels/centroid_smoothing.h), its block
// coloring (engine/vertex_coloring.h) and the sweeps that open the first
// pass: unit cases, the contract after every committed move on a
// marching-cubes mesh, and the engine's report of it.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "engine/vertex_coloring.h"
#include "generate/implicit_shapes.h"
#include "kernels/centroid_smoothing.h"
#include "mesh/corner_mesh_integrity.h"
#include "mesh/degrees.h"
#include "operator_bench.h"
#include "test_support.h"

using namespace ninety;

namespace {

using Bench = test::OperatorBench;
using test::MeshAngles;

// The star of v as the smoothing move compares it.
StarQuality star_of(const CornerMesh& mesh, int32_t v, double cos_max) {
  VoidRegion region;
  REQUIRE(build_star_void(mesh, v, region));
  return star_quality(mesh, region, position(mesh, v), cos_max);
}

FlatMesh mc_sphere() { return generate::isosurface(generate::Shape::Sphere, 14, 3); }

}  // namespace

TEST_CASE("smoothing: a displaced lattice vertex goes back to its ring's centroid", "[smoothing]") {
  FlatMesh f = test::triangle_lattice(7, 7);
  const int32_t v = 3 * 7 + 3;
  const double x0 = f.x[v], y0 = f.y[v];
  f.x[v] += 0.42;
  f.y[v] += 0.12;
  Bench b(f);
  REQUIRE(test::measure_angles(b.mesh, b.bounds.cos_max).bad > 0);
  auto ctx = b.context();
  REQUIRE(smooth_toward_centroid(ctx, v));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(test::measure_angles(b.mesh, b.bounds.cos_max).bad == 0);
  // Its ring is a regular hexagon about the lattice point: the whole step.
  CHECK(b.mesh.x[v] == Approx(x0).margin(1e-12));
  CHECK(b.mesh.y[v] == Approx(y0).margin(1e-12));
  CHECK(b.mesh.z[v] == 0.0);  // on the input surface
}

TEST_CASE("smoothing: a vertex its centroid would not improve is left bit-identical", "[smoothing]") {
  SECTION("already at the centroid") {
    Bench b(test::triangle_lattice(7, 7));
    const test::Snapshot before(b.mesh);
    auto ctx = b.context();
    CHECK_FALSE(smooth_toward_centroid(ctx, 3 * 7 + 3));
    CHECK(before.same_as(b.mesh));
  }
  SECTION("a boundary vertex") {
    FlatMesh f = test::triangle_lattice(7, 7);
    f.x[3] += 0.3;  // on the bottom row
    Bench b(f);
    const test::Snapshot before(b.mesh);
    auto ctx = b.context();
    CHECK_FALSE(smooth_toward_centroid(ctx, 3));
    CHECK(before.same_as(b.mesh));
  }
}

TEST_CASE("smoothing: a move that would lower the star's smallest angle is refused", "[smoothing]") {
  // Pareto, not a trade: the star's smallest angle never falls, even for
  // fewer obtuse triangles. star_improves is the judge of every move.
  StarQuality before{2, std::cos(100 * kRadiansPerDegree), std::cos(30 * kRadiansPerDegree)};
  StarQuality fewer_obtuse_thinner = before;
  fewer_obtuse_thinner.obtuse = 1;
  fewer_obtuse_thinner.smallest_cos = std::cos(29 * kRadiansPerDegree);
  CHECK_FALSE(star_improves(before, fewer_obtuse_thinner, 0.0));
  StarQuality fewer_obtuse = before;
  fewer_obtuse.obtuse = 1;
  CHECK(star_improves(before, fewer_obtuse, 0.0));
  StarQuality same = before;
  CHECK_FALSE(star_improves(before, same, 0.0));  // nothing better: no move
  StarQuality lower_largest = before;
  lower_largest.largest_cos = std::cos(95 * kRadiansPerDegree);
  CHECK(star_improves(before, lower_largest, 0.0));
  StarQuality wider_largest = fewer_obtuse;
  wider_largest.largest_cos = std::cos(101 * kRadiansPerDegree);
  CHECK_FALSE(star_improves(before, wider_largest, 0.0));
}

TEST_CASE("smoothing: every committed move keeps the contract on a marching-cubes sphere", "[smoothing][property]") {
  const FlatMesh input = mc_sphere();
  Bench b(input);
  const MeshAngles start = test::floor_at_input_minimum(b);
  REQUIRE(start.bad > 0);
  const double tolerance = 1e-12 * b.surface->bbox_diagonal();
  auto ctx = b.context();
  int64_t moves = 0, bad = start.bad;
  for (int sweep = 0; sweep < 3; ++sweep)
    for (int32_t v = 0; v < b.mesh.vertex_slots(); ++v) {
      const test::Snapshot snapshot(b.mesh);
      const StarQuality before = star_of(b.mesh, v, b.bounds.cos_max);
      if (!smooth_toward_centroid(ctx, v)) {
        REQUIRE(snapshot.same_as(b.mesh));
        continue;
      }
      ++moves;
      const StarQuality after = star_of(b.mesh, v, b.bounds.cos_max);
      CHECK(after.obtuse <= before.obtuse);
      CHECK(after.largest_cos >= std::min(before.largest_cos, b.bounds.cos_max));
      CHECK(after.smallest_cos <= before.smallest_cos);
      const MeshAngles now = test::measure_angles(b.mesh, b.bounds.cos_max);
      CHECK(now.bad <= bad);
      CHECK(now.min_angle >= start.min_angle);
      bad = now.bad;
      CHECK(b.surface->closest_point(position(b.mesh, v)).distance <= tolerance);
      REQUIRE(check_corner_mesh(b.mesh).empty());
      // Only v moved, and the topology is untouched.
      CHECK(snapshot.V == b.mesh.V);
      CHECK(snapshot.O == b.mesh.O);
    }
  CHECK(moves > 0);
  // Most of the work it is there for: the sphere's bad triangles more than halve.
  CHECK(2 * bad < start.bad);
}

TEST_CASE("smoothing: skipping unchanged failures gives the positions of trying every vertex", "[smoothing]") {
  Bench plain(mc_sphere()), stamped(mc_sphere());
  auto plain_ctx = plain.context();
  auto stamped_ctx = stamped.context();
  std::vector<int32_t> tried_at(static_cast<std::size_t>(stamped.mesh.vertex_slots()), -1), moved_at(tried_at);
  int64_t moves = 0;
  for (int sweep = 0; sweep < 4; ++sweep)
    for (int32_t v = 0; v < plain.mesh.vertex_slots(); ++v) {
      // Each attempt its own stamp: it sees every move before it.
      SmoothingStamps stamps{tried_at.data(), moved_at.data(), sweep * plain.mesh.vertex_slots() + v};
      const bool a = smooth_toward_centroid(plain_ctx, v);
      const bool b = smooth_toward_centroid(stamped_ctx, v, &stamps);
      REQUIRE(a == b);
      moves += a;
    }
  CHECK(moves > 0);
  CHECK(plain.mesh.x == stamped.mesh.x);
  CHECK(plain.mesh.y == stamped.mesh.y);
  CHECK(plain.mesh.z == stamped.mesh.z);
}

TEST_CASE("smoothing: the vertex blocks of one color are three edges apart", "[smoothing]") {
  const CornerMesh mesh = CornerMesh::from_flat(mc_sphere());
  std::vector<int32_t> vertices;
  for (int32_t v = 0; v < mesh.vertex_slots(); ++v) vertices.push_back(v);
  constexpr std::size_t kBlock = 16;
  VertexBlockColoring coloring;
  coloring.build(mesh, vertices, kBlock);
  REQUIRE(coloring.colors() > 1);
  std::vector<int> seen(vertices.size(), 0);
  std::vector<int32_t> corners;
  for (int32_t c = 0; c < coloring.colors(); ++c) {
    // Closed one-rings of different blocks of the class never share a vertex.
    std::vector<int32_t> owner(static_cast<std::size_t>(mesh.vertex_slots()), -1);
    int conflicts = 0;
    for (const int32_t* b = coloring.class_begin(c); b != coloring.class_end(c); ++b)
      for (std::size_t i = static_cast<std::size_t>(*b) * kBlock; i < std::min(vertices.size(), (static_cast<std::size_t>(*b) + 1) * kBlock); ++i) {
        ++seen[i];
        mesh.corners_around(vertices[i], corners);
        std::vector<int32_t> ring{vertices[i]};
        for (int32_t k : corners) ring.push_back(mesh.V[CornerMesh::next(k)]);
        for (int32_t u : ring) {
          if (owner[static_cast<std::size_t>(u)] >= 0 && owner[static_cast<std::size_t>(u)] != *b) ++conflicts;
          owner[static_cast<std::size_t>(u)] = *b;
        }
      }
    CHECK(conflicts == 0);
  }
  // Every vertex in exactly one class (a closed sphere needs far fewer than 64 colors).
  CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST_CASE("engine: the first pass opens with centroid smoothing sweeps", "[smoothing][e2e]") {
  const FlatMesh input = mc_sphere();
  RemeshOptions options;
  options.quiet = true;
  std::vector<SmoothingProgress> sweeps;
  int64_t bad_before = 0, first_pass_before = -1;
  {
    Remesher remesher(input, options);
    bad_before = remesher.tracked_bad();
    remesher.on_smoothing = [&](const SmoothingProgress& p) {
      CHECK(p.obtuse == remesher.count_bad());  // the tracked set stays exact
      sweeps.push_back(p);
    };
    remesher.on_pass = [&](const PassResult& pass, const ScheduleState&) {
      if (first_pass_before < 0) first_pass_before = pass.obtuse_before;
    };
    FixedSchedule schedule;
    const RemeshReport report = remesher.run(schedule);
    CHECK(report.out.obtuse == 0);
    REQUIRE_FALSE(sweeps.empty());
    CHECK(static_cast<int>(sweeps.size()) <= options.smoothing_sweeps);
    int64_t moved = 0, last = bad_before;
    for (std::size_t k = 0; k < sweeps.size(); ++k) {
      CHECK(sweeps[k].sweep == static_cast<int>(k));
      CHECK(sweeps[k].moved <= sweeps[k].tried);
      CHECK(sweeps[k].obtuse <= last);  // never up
      last = sweeps[k].obtuse;
      moved += sweeps[k].moved;
    }
    CHECK(sweeps.front().obtuse < bad_before);
    CHECK(report.smoothing_moves == moved);
    CHECK(first_pass_before == bad_before);  // the first pass counts from before the smoothing
  }
  SECTION("none with smoothing_sweeps = 0") {
    options.smoothing_sweeps = 0;
    Remesher remesher(input, options);
    int calls = 0;
    remesher.on_smoothing = [&](const SmoothingProgress&) { ++calls; };
    FixedSchedule schedule;
    const RemeshReport report = remesher.run(schedule);
    CHECK(report.out.obtuse == 0);
    CHECK(calls == 0);
    CHECK(report.smoothing_moves == 0);
  }
}
