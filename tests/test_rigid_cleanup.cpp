// The topological clean-up that opens the first pass: the short-edge
// collapse (kernels/short_edge_collapse.h), the valence-raising flip
// (kernels/valence_raising_flip.h) and the engine's use of both. Unit
// cases on lattices, the contract after every committed move on a
// marching-cubes sphere, and the engine's report.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "generate/implicit_shapes.h"
#include "kernels/centroid_smoothing.h"
#include "kernels/edge_flip.h"
#include "kernels/short_edge_collapse.h"
#include "kernels/valence_raising_flip.h"
#include "mesh/corner_mesh_integrity.h"
#include "operator_bench.h"
#include "test_support.h"

using namespace ninety;

namespace {

using Bench = test::OperatorBench;
using test::MeshAngles;

constexpr int kRows = 7, kCols = 7;
constexpr int32_t kCentre = 3 * kCols + 3;

// The corner facing edge (u, w), in a triangle that has it.
int32_t corner_facing(const CornerMesh& mesh, int32_t u, int32_t w) {
  for (int32_t c = 0; c < 3 * mesh.face_slots(); ++c)
    if (mesh.V[CornerMesh::next(c)] == u && mesh.V[CornerMesh::prev(c)] == w) return c;
  return -1;
}

// The ring of v, in order.
std::vector<int32_t> ring_of(const CornerMesh& mesh, int32_t v) {
  std::vector<int32_t> corners, ring;
  mesh.corners_around(v, corners);
  for (int32_t c : corners) ring.push_back(mesh.V[CornerMesh::next(c)]);
  return ring;
}

FlatMesh mc_sphere() { return generate::isosurface(generate::Shape::Sphere, 14, 3); }

}  // namespace

TEST_CASE("valence flip: a lattice vertex left with four triangles gets a fifth neighbour back", "[cleanup]") {
  Bench b(test::triangle_lattice(kRows, kCols));
  // Two spokes of the centre flipped away: four triangles, two of its
  // angles 120 degrees.
  const std::vector<int32_t> ring = ring_of(b.mesh, kCentre);
  REQUIRE(ring.size() == 6);
  for (int32_t a : {ring[0], ring[3]}) {
    FlipRecord record;
    REQUIRE(flip_edge(b.mesh, corner_facing(b.mesh, kCentre, a), b.bounds, record));
  }
  REQUIRE(b.mesh.valence(kCentre) == 4);
  const MeshAngles before = test::measure_angles(b.mesh, b.bounds.cos_max);
  REQUIRE(before.bad > 0);
  auto ctx = b.context();
  std::array<int32_t, 4> changed{};
  REQUIRE(raise_valence_by_flip(ctx, kCentre, &changed));
  CHECK(changed[0] == kCentre);
  CHECK(b.mesh.valence(kCentre) == 5);
  CHECK(check_corner_mesh(b.mesh).empty());
  const MeshAngles after = test::measure_angles(b.mesh, b.bounds.cos_max);
  CHECK(after.bad < before.bad);
  CHECK(after.min_angle >= before.min_angle);
  CHECK(b.mesh.z[kCentre] == 0.0);  // on the input surface
}

TEST_CASE("valence flip: which vertices are rigid depends on the angle bound", "[cleanup]") {
  // Apex angles summing to 360 degrees fit under the bound only with more
  // than 360 / bound of them (exactly at it only when all are equal).
  auto rigid_at = [](double max_angle) {
    AngleBounds bounds;
    bounds.max_angle = max_angle;
    bounds.finalize();
    return rigid_valence(bounds);
  };
  CHECK(rigid_at(90) == 4);
  CHECK(rigid_at(80) == 4);
  CHECK(rigid_at(72) == 5);
  CHECK(rigid_at(70) == 5);
  CHECK(rigid_at(60) == 6);
  CHECK(rigid_at(120) == 3);
}

TEST_CASE("valence flip: vertices it is not for are left bit-identical", "[cleanup]") {
  SECTION("six triangles") {
    Bench b(test::triangle_lattice(kRows, kCols));
    const test::Snapshot before(b.mesh);
    auto ctx = b.context();
    CHECK_FALSE(raise_valence_by_flip(ctx, kCentre));
    CHECK(before.same_as(b.mesh));
  }
  SECTION("a boundary vertex") {
    Bench b(test::triangle_lattice(kRows, kCols));
    const test::Snapshot before(b.mesh);
    auto ctx = b.context();
    CHECK_FALSE(raise_valence_by_flip(ctx, 0));  // a corner of the lattice
    CHECK(before.same_as(b.mesh));
  }
}

TEST_CASE("short-edge collapse: two almost coincident lattice vertices become one", "[cleanup]") {
  FlatMesh f = test::triangle_lattice(kRows, kCols);
  const int32_t w = kCentre + 1;  // the centre's right-hand neighbour
  // w a hundredth of the edge from the centre: two slivers and obtuse
  // triangles around them.
  f.x[w] = f.x[kCentre] + 0.01;
  f.y[w] = f.y[kCentre] + 0.002;
  Bench b(f);
  const MeshAngles before = test::measure_angles(b.mesh, b.bounds.cos_max);
  REQUIRE(before.bad > 0);
  REQUIRE(before.min_angle < 3);
  const int32_t faces = b.mesh.live_faces(), vertices = b.mesh.live_vertices();
  auto ctx = b.context();
  const int32_t v = collapse_short_edge(ctx, kCentre, w);
  REQUIRE(v >= 0);
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(b.mesh.live_faces() == faces - 2);  // the two slivers
  CHECK(b.mesh.live_vertices() == vertices - 1);
  // The merged vertex has eight neighbours, so the lattice's obtuse
  // triangles stay as many; the slivers' thin angles are gone.
  const MeshAngles after = test::measure_angles(b.mesh, b.bounds.cos_max);
  CHECK(after.bad <= before.bad);
  CHECK(after.min_angle > 10 * before.min_angle);
  CHECK(b.mesh.z[v] == 0.0);
}

// The lattice with its centre vertex replaced by a tiny triangle (three
// vertices a hundredth of an edge from where the centre was, toward the
// middles of three of its six triangles): ten triangles instead of six,
// needles from the tiny triangle's sides out to the old ring. Returns the
// three vertices.
std::array<int32_t, 3> replace_centre_by_tiny_triangle(FlatMesh& f) {
  // The centre's ring, counter-clockwise: each of its triangles (centre, p, q) links p to q.
  std::vector<int32_t> next_of(f.num_vertices(), -1), kept;
  for (std::size_t t = 0; t < f.num_faces(); ++t) {
    const int32_t* c = &f.faces[3 * t];
    int k = 0;
    while (k < 3 && c[k] != kCentre) ++k;
    if (k == 3) {
      kept.insert(kept.end(), c, c + 3);
      continue;
    }
    next_of[c[(k + 1) % 3]] = c[(k + 2) % 3];
  }
  std::vector<int32_t> ring;
  int32_t start = -1;
  for (std::size_t v = 0; v < next_of.size() && start < 0; ++v)
    if (next_of[v] >= 0) start = static_cast<int32_t>(v);
  for (int32_t v = start; ring.empty() || v != start; v = next_of[v]) ring.push_back(v);
  REQUIRE(ring.size() == 6);
  f.faces = kept;
  // The first of the three is the centre itself, moved (no vertex is left unused).
  std::array<int32_t, 3> tiny{};
  const double cx = f.x[kCentre], cy = f.y[kCentre];
  for (int i = 0; i < 3; ++i) {
    // Toward the middle of the triangle (centre, ring[2i], ring[2i+1]).
    const int32_t p = ring[2 * i], q = ring[2 * i + 1];
    const double dx = 0.5 * (f.x[p] + f.x[q]) - cx, dy = 0.5 * (f.y[p] + f.y[q]) - cy;
    const double scale = 0.01 / std::sqrt(dx * dx + dy * dy);
    if (i == 0) {
      tiny[i] = kCentre;
      f.x[kCentre] = cx + scale * dx;
      f.y[kCentre] = cy + scale * dy;
    } else {
      tiny[i] = static_cast<int32_t>(f.num_vertices());
      f.add_vertex(cx + scale * dx, cy + scale * dy, 0.0);
    }
  }
  const int32_t a = tiny[0], b = tiny[1], c = tiny[2];
  const std::vector<int32_t>& n = ring;
  f.add_face(a, n[0], n[1]);
  f.add_face(a, n[1], b);
  f.add_face(b, n[1], n[2]);
  f.add_face(b, n[2], n[3]);
  f.add_face(b, n[3], c);
  f.add_face(c, n[3], n[4]);
  f.add_face(c, n[4], n[5]);
  f.add_face(c, n[5], a);
  f.add_face(a, n[5], n[0]);
  f.add_face(a, b, c);
  return tiny;
}

TEST_CASE("cluster collapse: a tiny triangle's three vertices become one", "[cleanup]") {
  FlatMesh f = test::triangle_lattice(kRows, kCols);
  const std::array<int32_t, 3> three = replace_centre_by_tiny_triangle(f);
  Bench b(f);
  const MeshAngles before = test::measure_angles(b.mesh, b.bounds.cos_max);
  REQUIRE(before.min_angle < 3);  // the needles from the tiny triangle's sides
  const int32_t faces = b.mesh.live_faces(), vertices = b.mesh.live_vertices();
  SECTION("collapse_cluster") {
    auto ctx = b.context();
    const int32_t v = collapse_cluster(ctx, three.data(), 3);
    REQUIRE(v >= 0);
    CHECK(check_corner_mesh(b.mesh).empty());
    CHECK(b.mesh.live_faces() == faces - 4);  // the lattice's six triangles again
    CHECK(b.mesh.live_vertices() == vertices - 2);
    for (int32_t gone : three)
      if (gone != v) CHECK_FALSE(b.mesh.vertex_alive(gone));
    const MeshAngles after = test::measure_angles(b.mesh, b.bounds.cos_max);
    CHECK(after.bad <= before.bad);
    CHECK(after.min_angle > 10 * before.min_angle);
    CHECK(b.mesh.z[v] == 0.0);
  }
  SECTION("found from one of its short edges, within reach") {
    auto ctx = b.context();
    CHECK(collapse_tiny_triangle_on(ctx, three[0], three[1], {three[0], three[0], three[0]}) >= 0);
    CHECK(b.mesh.live_faces() == faces - 4);
  }
  SECTION("not when its third vertex is beyond reach") {
    const test::Snapshot unchanged(b.mesh);
    auto ctx = b.context();
    CHECK(collapse_tiny_triangle_on(ctx, three[0], three[1], {0, 0, 0}) < 0);  // a lattice corner
    CHECK(unchanged.same_as(b.mesh));
  }
}

TEST_CASE("cluster collapse: a regular lattice's triangle is refused bit-identically", "[cleanup]") {
  // Its sides are as long as the edge, so it is tried; one vertex for three
  // leaves nine neighbours and angles far from 60 degrees: worse.
  Bench b(test::triangle_lattice(kRows, kCols));
  const test::Snapshot unchanged(b.mesh);
  auto ctx = b.context();
  CHECK(collapse_tiny_triangle_on(ctx, kCentre, kCentre + 1, {kCentre, kCentre + 1, kCentre}) < 0);
  CHECK(unchanged.same_as(b.mesh));
}

namespace {

// The equator of the octahedra below: vertices 0-3 at x+, y+, x-, y-.
FlatMesh octahedron_equator() {
  FlatMesh f;
  f.add_vertex(1, 0, 0);
  f.add_vertex(0, 1, 0);
  f.add_vertex(-1, 0, 0);
  f.add_vertex(0, -1, 0);
  return f;
}

// A closed octahedron around the origin (the equator, then the top and the
// bottom), its top pulled toward x+: the edge between them is short and its
// triangles thin.
FlatMesh octahedron_with_top_near_x() {
  FlatMesh f = octahedron_equator();
  f.add_vertex(0.9, 0.05, 0.25);  // 4: the top
  f.add_vertex(0, 0, -1);         // 5: the bottom
  for (int32_t i = 0; i < 4; ++i) {
    f.add_face(i, (i + 1) % 4, 4);
    f.add_face((i + 1) % 4, i, 5);
  }
  return f;
}

// The regular octahedron with its top split in two vertices 0.04 apart
// along x: seven vertices, ten triangles.
FlatMesh octahedron_with_split_top() {
  FlatMesh f = octahedron_equator();
  f.add_vertex(0.02, 0, 1);   // 4: takes the triangles on x+ y+ and y+ x-
  f.add_vertex(-0.02, 0, 1);  // 5: those on x- y- and y- x+
  f.add_vertex(0, 0, -1);     // 6: the bottom
  for (int32_t i = 0; i < 4; ++i) f.add_face((i + 1) % 4, i, 6);
  f.add_face(0, 1, 4);
  f.add_face(1, 2, 4);
  f.add_face(2, 5, 4);
  f.add_face(2, 3, 5);
  f.add_face(3, 0, 5);
  f.add_face(0, 4, 5);
  return f;
}

}  // namespace

TEST_CASE("short-edge collapse: a small closed component never shrinks to a bipyramid or a tetrahedron",
          "[cleanup]") {
  // Marching cubes makes such components (an octahedron around a lone grid
  // corner inside the surface); shrunk to four or five vertices, they kept
  // obtuse triangles that nothing else could clear on generated gyroids.
  // Every crease of so small a closed surface is sharp, so the fold and
  // crease bounds alone refuse most collapses there; lifted here, the
  // refusal is the rule's (with the rule off, the octahedron's collapses
  // below are taken).
  auto without_fold_and_crease_bounds = [](Bench& b) {
    b.bounds.fold_angle = 170;
    b.bounds.crease_angle = 170;
    b.bounds.finalize();
  };
  SECTION("an octahedron's short edge and its triangles are refused, bit-identically (also by the ejection)") {
    Bench b(octahedron_with_top_near_x());
    without_fold_and_crease_bounds(b);
    const test::Snapshot unchanged(b.mesh);
    auto ctx = b.context();
    RandomStream rng(1, 0);
    CHECK_FALSE(eject_edge(ctx, 4, 0, AcceptMode::Improving, rng));  // the ejection asks the same rule
    const int32_t three[3] = {4, 0, 1};
    CHECK(collapse_cluster(ctx, three, 3) < 0);
    CHECK(collapse_short_edge(ctx, 4, 0) < 0);
    CHECK(unchanged.same_as(b.mesh));
  }
  SECTION("seven vertices may become the octahedron") {
    Bench b(octahedron_with_split_top());
    without_fold_and_crease_bounds(b);
    auto ctx = b.context();
    REQUIRE(collapse_short_edge(ctx, 4, 5) >= 0);
    CHECK(check_corner_mesh(b.mesh).empty());
    CHECK(b.mesh.live_vertices() == 6);
    CHECK(b.mesh.live_faces() == 8);
    CHECK(test::measure_angles(b.mesh, b.bounds.cos_max).bad == 0);
  }
}

TEST_CASE("short-edge collapse: an edge whose collapse would make things worse is refused", "[cleanup]") {
  // In the regular lattice any collapse leaves a vertex with eight
  // neighbours and angles far from 60 degrees: worse, never better.
  Bench b(test::triangle_lattice(kRows, kCols));
  const test::Snapshot before(b.mesh);
  auto ctx = b.context();
  CHECK(collapse_short_edge(ctx, kCentre, kCentre + 1) < 0);
  CHECK(before.same_as(b.mesh));
  // sliver_edge finds no sliver there either.
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) CHECK(sliver_edge(b.mesh, t, 3.0)[0] < 0);
}

TEST_CASE("clean-up: every committed collapse and flip keeps the contract on a marching-cubes sphere",
          "[cleanup][property]") {
  Bench b(mc_sphere());
  const MeshAngles start = test::floor_at_input_minimum(b);
  REQUIRE(start.bad > 0);
  const double tolerance = 1e-12 * b.surface->bbox_diagonal();
  auto ctx = b.context();
  MeshAngles now = start;
  auto check_after_commit = [&](const std::vector<int32_t>& moved) {
    const MeshAngles after = test::measure_angles(b.mesh, b.bounds.cos_max);
    CHECK(after.bad <= now.bad);
    CHECK(after.min_angle >= now.min_angle);  // never down, for either move
    now = after;
    REQUIRE(check_corner_mesh(b.mesh).empty());
    for (int32_t v : moved) CHECK(b.surface->closest_point(position(b.mesh, v)).distance <= tolerance);
  };
  int collapses = 0, flips = 0;
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
    const std::array<int32_t, 2> edge = sliver_edge(b.mesh, t, 3.0);
    if (edge[0] < 0) continue;
    const test::Snapshot snapshot(b.mesh);
    const int32_t v = collapse_short_edge(ctx, edge[0], edge[1]);
    if (v < 0) {
      REQUIRE(snapshot.same_as(b.mesh));
      continue;
    }
    ++collapses;
    CHECK_FALSE(b.mesh.vertex_alive(edge[0] == v ? edge[1] : edge[0]));
    check_after_commit({v});
  }
  // The escape's move: where a thin triangle's short edge will not go
  // alone, the tiny triangle on it.
  int triples = 0;
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
    const std::array<int32_t, 2> edge = sliver_edge(b.mesh, t, 15.0);
    if (edge[0] < 0) continue;
    const test::Snapshot snapshot(b.mesh);
    const int32_t v = collapse_tiny_triangle_on(ctx, edge[0], edge[1], {edge[0], edge[1], edge[0]});
    if (v < 0) {
      REQUIRE(snapshot.same_as(b.mesh));
      continue;
    }
    ++triples;
    CHECK(b.mesh.live_vertices() == static_cast<int32_t>(std::count_if(snapshot.vc.begin(), snapshot.vc.end(), [](int32_t c) { return c >= 0; })) - 2);
    check_after_commit({v});
  }
  for (int32_t v = 0; v < b.mesh.vertex_slots(); ++v) {
    if (!b.mesh.vertex_alive(v)) continue;
    const int32_t valence = b.mesh.valence(v);
    const test::Snapshot snapshot(b.mesh);
    std::array<int32_t, 4> changed{};
    if (!raise_valence_by_flip(ctx, v, &changed)) {
      REQUIRE(snapshot.same_as(b.mesh));
      continue;
    }
    ++flips;
    CHECK(valence <= 4);
    CHECK(b.mesh.valence(v) == valence + 1);
    check_after_commit({v});
    // Only v may have moved.
    for (int32_t u = 0; u < b.mesh.vertex_slots(); ++u)
      if (u != v) CHECK((snapshot.x[u] == b.mesh.x[u] && snapshot.y[u] == b.mesh.y[u] && snapshot.z[u] == b.mesh.z[u]));
  }
  INFO(collapses << " collapses, " << triples << " tiny triangles, " << flips << " flips");
  CHECK(collapses > 0);
  CHECK(triples > 0);
  CHECK(flips > 0);
  CHECK(now.bad < start.bad);
  CHECK(now.min_angle > start.min_angle);  // the slivers went
}

TEST_CASE("engine: the first pass opens with the clean-up, reported once", "[cleanup][e2e]") {
  const FlatMesh input = mc_sphere();
  RemeshOptions options;
  options.quiet = true;
  std::vector<CleanupProgress> calls;
  int64_t bad_before = 0;
  bool smoothing_after = false;
  {
    Remesher remesher(input, options);
    bad_before = remesher.tracked_bad();
    remesher.on_cleanup = [&](const CleanupProgress& p) {
      CHECK(p.obtuse == remesher.count_bad());  // the tracked set stays exact
      CHECK_FALSE(smoothing_after);
      calls.push_back(p);
    };
    remesher.on_smoothing = [&](const SmoothingProgress&) { smoothing_after = !calls.empty(); };
    FixedSchedule schedule;
    const RemeshReport report = remesher.run(schedule);
    CHECK(report.out.obtuse == 0);
    REQUIRE(calls.size() == 1);
    const CleanupProgress& p = calls.front();
    CHECK(p.collapsed > 0);
    CHECK(p.collapsed <= p.slivers);
    CHECK(p.flipped > 0);
    CHECK(p.flipped <= p.rigid);
    CHECK(p.obtuse < bad_before);
    CHECK(smoothing_after);
    CHECK(report.sliver_collapses == p.collapsed);
    CHECK(report.rigid_flips == p.flipped);
  }
  SECTION("none with smoothing_sweeps = 0, nor with sliver_degrees = 0") {
    options.smoothing_sweeps = 0;
    Remesher remesher(input, options);
    remesher.on_cleanup = [&](const CleanupProgress&) { FAIL("no clean-up expected"); };
    FixedSchedule schedule;
    const RemeshReport report = remesher.run(schedule);
    CHECK(report.out.obtuse == 0);
    CHECK(report.sliver_collapses == 0);
    CHECK(report.rigid_flips == 0);

    RemeshOptions no_collapse;
    no_collapse.quiet = true;
    no_collapse.sliver_degrees = 0;
    Remesher flips_only(input, no_collapse);
    FixedSchedule schedule2;
    const RemeshReport r2 = flips_only.run(schedule2);
    CHECK(r2.sliver_collapses == 0);
    CHECK(r2.rigid_flips > 0);
  }
}
