// Property tests: every invariant of the quality contract, checked after
// every single operator application on real meshes. A failed application
// must leave the mesh bit-identical; a committed one must keep the corner
// table an oriented manifold, create no degenerate triangle, never raise the
// obtuse count, never take an angle below the floor, and put every new or
// moved vertex on the input surface.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "io/read_mesh.h"
#include "kernels/operator.h"
#include "generate/jitter.h"
#include "generate/subdivide.h"
#include "mesh/corner_mesh_integrity.h"
#include "mesh/feature_edges.h"
#include "operator_bench.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"
#include "test_support.h"

using namespace ninety;

namespace {

using Angles = test::MeshAngles;

struct Stats {
  int64_t attempts = 0, commits = 0;
  std::array<int64_t, 16> by_move{};  // commits per move
};

// The moves checked: the five operators, then the engine's escapes for
// triangles that resist them (flip-then-relocate, assisted relocation, joint
// relocation of a vertex with its one-ring and with its two-ring, valence
// transfer).
constexpr int kMoves = kOperatorCount + 5;
const char* move_name(int move) {
  if (move < kOperatorCount) return operator_name(static_cast<Operator>(move));
  if (move == kOperatorCount) return "flip_then_relocate";
  if (move == kOperatorCount + 1) return "assisted_relocation";
  if (move == kOperatorCount + 4) return "valence_transfer";
  return move == kOperatorCount + 2 ? "joint_relocation (depth 1)" : "joint_relocation (depth 2)";
}
bool apply_move(int move, OperatorContext& ctx, int32_t t, RandomStream& rng) {
  if (move < kOperatorCount) return apply_operator(static_cast<Operator>(move), ctx, t, rng);
  if (move == kOperatorCount) return flip_then_relocate(ctx, t, rng);
  if (move == kOperatorCount + 1) return assisted_relocation(ctx, t, 4, rng);
  if (move == kOperatorCount + 4) return valence_transfer(ctx, t, rng);
  return joint_relocation(ctx, t, move - kOperatorCount - 1, rng);
}

// Runs `rounds` rounds of every move over every bad triangle, with every
// invariant checked after every application; vertices with pinned[v] set
// (a repaired mesh's, quality/mesh_repair.h) and the ends of the feature
// edges at `feature_angle` (mesh/feature_edges.h) must stay where they
// are, and every edge the mesh keeps (between two vertices pinned by the
// repair, a feature edge) must stay.
Stats run_checked(const FlatMesh& input, int rounds, int max_attempts_per_pass, double floor = -1,
                  std::vector<uint8_t> pinned = {}, double feature_angle = 180.0) {
  SurfaceIndex surface(input);
  CornerMesh mesh = CornerMesh::from_flat(input);
  mesh.pinned = pinned;
  keep_feature_edges(mesh, feature_angle);
  pinned = mesh.pinned;
  std::vector<std::array<int32_t, 2>> pinned_edges;
  for (int32_t c = 0; c < mesh.face_slots() * 3; ++c) {
    const int32_t u = mesh.V[CornerMesh::next(c)], w = mesh.V[CornerMesh::prev(c)];
    if (mesh.edge_is_kept(u, w) && u < w) pinned_edges.push_back({u, w});
  }
  BoundaryTrack track;
  track.init(mesh, surface);
  AngleBounds bounds;
  bounds.max_angle = 90;
  bounds.min_angle = floor >= 0 ? floor : test::measure_angles(mesh, 0.0).min_angle;
  bounds.finalize();
  const double floor_angle = bounds.min_angle;
  const double cos_bad = cos_degrees(90.0);
  const double tolerance = 1e-12 * surface.bbox_diagonal();
  Stats stats;
  std::array<int64_t, kMoves> commits_by_move{};
  for (int round = 0; round < rounds; ++round) {
    for (int o = 0; o < kMoves; ++o) {
      OperatorContext ctx{mesh, surface, track, bounds, SamplerOptions{}, AcceptMode::Strict, round > 0, 0};
      std::vector<int32_t> bad;
      for (int32_t t = 0; t < mesh.face_slots(); ++t)
        if (mesh.face_alive(t) && is_bad_triangle(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                                                  position(mesh, mesh.V[3 * t + 2]), cos_bad))
          bad.push_back(t);
      if (static_cast<int>(bad.size()) > max_attempts_per_pass) bad.resize(static_cast<std::size_t>(max_attempts_per_pass));
      for (int32_t t : bad) {
        if (!mesh.face_alive(t)) continue;
        const Angles before = test::measure_angles(mesh, cos_bad);
        const test::Snapshot snapshot(mesh);
        RandomStream rng(11, static_cast<uint64_t>(round * kMoves + o), static_cast<uint64_t>(t));
        ++stats.attempts;
        const bool committed = apply_move(o, ctx, t, rng);
        if (!committed) {
          INFO(move_name(o) << " failed on triangle " << t);
          REQUIRE(snapshot.same_as(mesh));
          continue;
        }
        ++stats.commits;
        ++commits_by_move[static_cast<std::size_t>(o)];
        INFO(move_name(o) << " committed on triangle " << t);
        REQUIRE(check_corner_mesh(mesh) == "");
        const Angles after = test::measure_angles(mesh, cos_bad);
        REQUIRE(after.bad <= before.bad);
        REQUIRE(after.min_angle >= floor_angle - 1e-9);
        REQUIRE(after.min_angle > 0.0);
        for (std::size_t v = 0; v < pinned.size(); ++v)
          if (pinned[v])
            REQUIRE((mesh.vertex_alive(static_cast<int32_t>(v)) && mesh.x[v] == input.x[v] && mesh.y[v] == input.y[v] &&
                     mesh.z[v] == input.z[v]));
        for (const auto& e : pinned_edges) REQUIRE(mesh.joined(e[0], e[1]));
        // New or moved vertices lie on the input surface.
        for (int32_t v = 0; v < mesh.vertex_slots(); ++v) {
          if (!mesh.vertex_alive(v)) continue;
          const bool moved = v >= static_cast<int32_t>(snapshot.x.size()) || snapshot.vc[v] < 0 ||
                             snapshot.x[v] != mesh.x[v] || snapshot.y[v] != mesh.y[v] || snapshot.z[v] != mesh.z[v];
          if (!moved) continue;
          const auto cp = surface.closest_point(position(mesh, v));
          REQUIRE(cp.distance <= tolerance);
          // Orientation agrees with the input surface under the vertex.
          std::vector<int32_t> star;
          vertex_star(mesh, v, star);
          Vec3 n;
          for (int32_t f : star) n = n + face_normal(mesh, f);
          REQUIRE(dot(normalized(n), surface.triangle_normal(cp.triangle)) > 0.0);
        }
      }
    }
  }
  for (int o = 0; o < kMoves; ++o) stats.by_move[static_cast<std::size_t>(o)] = commits_by_move[static_cast<std::size_t>(o)];
  return stats;
}

}  // namespace

TEST_CASE("property: invariants after every operator on real meshes", "[property]") {
  for (const char* name : {"fd_femur.obj", "dr_femur.obj", "mps_nonuniform_homer.obj"}) {
    SECTION(name) {
      const FlatMesh input = read_mesh(test::bundled(name));
      const Stats s = run_checked(input, 2, 120);
      INFO(name << ": " << s.commits << " commits of " << s.attempts << " attempts");
      CHECK(s.commits > 0);
    }
  }
}

TEST_CASE("property: invariants after every operator on a mesh with boundary", "[property]") {
  // An open strip: the lattice with every interior vertex pushed off its
  // regular position, so that many triangles are obtuse.
  FlatMesh f = test::triangle_lattice(12, 12);
  RandomStream rng(5, 5);
  for (std::size_t v = 0; v < f.num_vertices(); ++v) {
    f.x[v] += 0.5 * (rng.uniform() - 0.5);
    f.y[v] += 0.5 * (rng.uniform() - 0.5);
  }
  const Stats s = run_checked(f, 2, 1000);
  CHECK(s.commits > 0);
}

TEST_CASE("property: invariants after every operator at a planar survivor", "[property]") {
  // The last obtuse triangle of a planar mesh with holes, with the floor of
  // its run (see data/planar_survivor.obj): valence transfer commits there.
  const FlatMesh input = read_mesh(test::bundled("planar_survivor.obj"));
  const Stats s = run_checked(input, 2, 1000, 4.345);
  CHECK(s.by_move[kOperatorCount + 4] > 0);
}

TEST_CASE("property: invariants after every operator on repaired non-manifold meshes, pinned vertices kept",
          "[property][repair]") {
  // A bow tie of two jittered lattices and a book of three: a pinched
  // vertex and a seam of non-manifold edges, split and pinned by the repair.
  FlatMesh sheets;
  RandomStream rng(7, 7);
  for (int page = 0; page < 3; ++page) {
    const FlatMesh lattice = test::triangle_lattice(8, 8);
    const auto base = static_cast<int32_t>(sheets.num_vertices());
    const double angle = 2.0943951023931953 * page;  // the pages turn about the x axis
    for (std::size_t v = 0; v < lattice.num_vertices(); ++v) {
      const bool spine = lattice.y[v] == 0;
      const double y = lattice.y[v] + (spine ? 0.0 : 0.5 * (rng.uniform() - 0.5));
      const double x = lattice.x[v] + (spine ? 0.0 : 0.5 * (rng.uniform() - 0.5));
      sheets.add_vertex(x, y * std::cos(angle), y * std::sin(angle));
    }
    for (int32_t i : lattice.faces) sheets.faces.push_back(i + base);
  }
  // Weld the spines: equal positions, one vertex.
  FlatMesh book;
  std::vector<int32_t> to(sheets.num_vertices());
  for (std::size_t v = 0; v < sheets.num_vertices(); ++v) {
    to[v] = static_cast<int32_t>(book.num_vertices());
    for (std::size_t w = 0; w < v; ++w)
      if (sheets.x[w] == sheets.x[v] && sheets.y[w] == sheets.y[v] && sheets.z[w] == sheets.z[v]) {
        to[v] = to[w];
        break;
      }
    if (to[v] == static_cast<int32_t>(book.num_vertices())) book.add_vertex(sheets.x[v], sheets.y[v], sheets.z[v]);
  }
  for (int32_t i : sheets.faces) book.faces.push_back(to[static_cast<std::size_t>(i)]);
  const RepairedMesh repaired = repair_mesh(book, "book");
  REQUIRE(repaired.counts.non_manifold_edges > 0);
  const Stats s = run_checked(repaired.mesh, 2, 1000, repaired.min_angle, repaired.pinned);
  INFO("book: " << s.commits << " commits of " << s.attempts << " attempts, " << compute_stats(repaired.mesh).obtuse
                << " obtuse");
  CHECK(s.commits > 0);

  const std::string beetle = std::string(NINETY_SOURCE_DIR) + "/../shared/data/real/beetle.obj";
  if (!test::exists(beetle)) {
    WARN("skipped beetle: " << beetle << " is absent");
    return;
  }
  const RepairedMesh r = repair_mesh(read_mesh(beetle), beetle);
  const Stats b = run_checked(r.mesh, 1, 150, r.min_angle, r.pinned);
  CHECK(b.commits > 0);
}

TEST_CASE("property: invariants after every operator with feature edges kept", "[property][feature]") {
  // A scan-like box: twelve creases of 90 degrees, cut into 8 edges each.
  FlatMesh box = generate::subdivide_midpoint(test::unit_cube(), 3);
  generate::jitter_vertices(box, 0.3, 5);
  const Stats s = run_checked(box, 2, 1000, -1, {}, 60.0);
  INFO(s.commits << " commits of " << s.attempts << " attempts");
  CHECK(s.commits > 0);
}
