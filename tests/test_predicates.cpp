// Unit tests of the geometric predicates: angles, the fan constraints (the
// diametral-sphere and slab primitives), exclusion of whole sub-triangles,
// closest points, and the counter-based random stream.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <tbb/task_arena.h>

#include "engine/remesher.h"
#include "engine/schedule.h"
#include "generate/implicit_shapes.h"
#include "io/read_mesh.h"
#include "kernels/ball_cover.h"
#include "kernels/dart_sampler.h"
#include "kernels/fan_constraints.h"
#include "kernels/surface_domain.h"
#include "kernels/void_region.h"
#include "mesh/degrees.h"
#include "mesh/random_stream.h"
#include "surface/surface_index.h"
#include "test_support.h"

using namespace ninety;

namespace {
// A regular n-gon fan around the origin in the plane z = 0.
FlatMesh regular_fan(int n, double radius = 1.0) {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    double a = 2 * kPi * i / n;
    m.add_vertex(radius * std::cos(a), radius * std::sin(a), 0);
  }
  for (int i = 0; i < n; ++i) m.add_face(0, 1 + i, 1 + (i + 1) % n);
  return m;
}

// The void of vertex 0 (the centre of regular_fan): its star.
VoidRegion star_of_centre(const CornerMesh& mesh) {
  VoidRegion region;
  std::vector<int32_t> star;
  vertex_star(mesh, 0, star);
  REQUIRE(build_closed_void(mesh, star, region));
  return region;
}

AngleBounds bounds(double max_angle, double min_angle) {
  AngleBounds b;
  b.max_angle = max_angle;
  b.min_angle = min_angle;
  b.finalize();
  return b;
}
}  // namespace

TEST_CASE("predicates: triangle angles of known triangles", "[predicates]") {
  double a[3];
  triangle_angles({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, a);
  CHECK(a[0] == Approx(90.0));
  CHECK(a[1] == Approx(45.0));
  CHECK(a[2] == Approx(45.0));
  triangle_angles({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, a);
  for (double x : a) CHECK(x == Approx(60.0));
  // Nearly degenerate: atan2 keeps tiny angles accurate.
  triangle_angles({0, 0, 0}, {1, 0, 0}, {0.5, 1e-9, 0}, a);
  CHECK(a[0] == Approx(std::atan(2e-9) * kDegreesPerRadian).epsilon(1e-6));
  CHECK(a[2] == Approx(180.0 - 2 * a[0]));
}

TEST_CASE("predicates: bad triangle test is exact at the bound", "[predicates]") {
  const double cos90 = cos_degrees(90.0);
  CHECK_FALSE(is_bad_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 0.5, 0}, cos90));  // right angle: not obtuse
  CHECK(is_bad_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 0.49, 0}, cos90));
  CHECK_FALSE(is_bad_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 0.51, 0}, cos90));
  // A general bound: an apex of 84.5 degrees breaks 80, one of 79.6 does not.
  CHECK(is_bad_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 0.55, 0}, std::cos(80 * kRadiansPerDegree)));
  CHECK_FALSE(is_bad_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 0.6, 0}, std::cos(80 * kRadiansPerDegree)));
}

TEST_CASE("predicates: fan constraints accept the centre of a regular hexagon", "[predicates]") {
  CornerMesh mesh = CornerMesh::from_flat(regular_fan(6));
  const VoidRegion region = star_of_centre(mesh);
  REQUIRE(region.ring.size() == 6);
  REQUIRE(region.interior == std::vector<int32_t>{0});
  FanConstraints fan(mesh, region, bounds(90, 30), AcceptMode::Strict);
  const double s = fan.score({0, 0, 0});
  REQUIRE(std::isfinite(s));
  CHECK(s == Approx(-std::cos(60 * kRadiansPerDegree)));  // the smallest angle created is 60
  // Near a ring vertex the apex angles open beyond 90: the diametral spheres exclude it.
  CHECK_FALSE(std::isfinite(fan.score({0.9, 0.05, 0})));
  // A stricter minimum angle rejects the same point.
  FanConstraints strict_min(mesh, region, bounds(90, 61), AcceptMode::Strict);
  CHECK_FALSE(std::isfinite(strict_min.score({0, 0, 0})));
  // An acute bound of 59 degrees cannot hold the equilateral fan either.
  FanConstraints acute(mesh, region, bounds(59, 0), AcceptMode::Strict);
  CHECK_FALSE(std::isfinite(acute.score({0, 0, 0})));
}

TEST_CASE("predicates: a square fan's centre is exactly right-angled and rejected", "[predicates]") {
  CornerMesh mesh = CornerMesh::from_flat(regular_fan(4));
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
  // Apex angles of 90 degrees break the internal margin that keeps written files safe.
  CHECK_FALSE(std::isfinite(fan.score({0, 0, 0})));
  FanConstraints loose(mesh, region, bounds(91, 0), AcceptMode::Strict);
  CHECK(std::isfinite(loose.score({0, 0, 0})));
}

TEST_CASE("predicates: folded points are rejected", "[predicates]") {
  FlatMesh flat = regular_fan(6);
  CornerMesh mesh = CornerMesh::from_flat(flat);
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
  // High above the plane every new triangle turns ~80 degrees from the old ones.
  CHECK_FALSE(std::isfinite(fan.score({0, 0, 3})));
  CHECK(std::isfinite(fan.score({0, 0, 0.05})));
}

TEST_CASE("predicates: excluded sub-triangles are exactly those inside one convex region", "[predicates]") {
  CornerMesh mesh = CornerMesh::from_flat(regular_fan(6));
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
  REQUIRE(fan.can_prune());
  // A tiny triangle at the midpoint of ring edge 1-2 lies inside its diametral ball.
  Vec3 a{1, 0, 0}, b{std::cos(kPi / 3), std::sin(kPi / 3), 0};
  Vec3 m = 0.5 * (a + b);
  CHECK(fan.excludes_triangle(m, m + Vec3{0.01, 0, 0}, m + Vec3{0, 0.01, 0}));
  // A triangle around the centre holds acceptable points: never excluded.
  CHECK_FALSE(fan.excludes_triangle({-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0, 0.05, 0}));
  // Every point of an excluded triangle scores -inf (sampled check).
  Vec3 q0 = m, q1 = m + Vec3{0.01, 0, 0}, q2 = m + Vec3{0, 0.01, 0};
  for (double u = 0; u <= 1; u += 0.25)
    for (double v = 0; u + v <= 1; v += 0.25) CHECK_FALSE(std::isfinite(fan.score(q0 + u * (q1 - q0) + v * (q2 - q0))));
}

TEST_CASE("predicates: the hopeless-void verdict under a regular star: slabs, fold wedges, balls, no area", "[predicates]") {
  CornerMesh mesh = CornerMesh::from_flat(regular_fan(6));
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
  REQUIRE(fan.can_rule_out());
  SampleDomain under;
  under.points = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0, 0.1, 0}};
  CHECK(fan.may_hold_apex(under));
  // Just outside ring vertex (1, 0, 0): both edges there see an obtuse base angle.
  SampleDomain outside;
  outside.points = {{1.2, -0.01, 0}, {1.3, 0, 0}, {1.2, 0.01, 0}};
  CHECK_FALSE(fan.may_hold_apex(outside));
  // A triangle reaching from outside back under the star meets them again.
  outside.points.insert(outside.points.end(), {{1.2, 0, 0}, {0, 0.05, 0}, {0, -0.05, 0}});
  CHECK(fan.may_hold_apex(outside));
  SampleDomain empty;
  CHECK_FALSE(fan.may_hold_apex(empty));
  // Inside every slab but high above the ring: every new triangle folds
  // ~70 degrees from the removed one, beyond the 40-degree bound.
  SampleDomain above;
  above.points = {{-0.1, -0.1, 2}, {0.1, -0.1, 2}, {0, 0.1, 2}};
  CHECK_FALSE(fan.may_hold_apex(above));
  // A slanted triangle reaching from there down under the star meets them.
  above.points = {{-0.1, -0.1, 2}, {0.1, -0.1, 2}, {0, 0.1, 0}};
  CHECK(fan.may_hold_apex(above));
  // Inside every slab and fold wedge but wholly inside ring edge 1-2's diametral ball.
  const Vec3 m = 0.5 * (Vec3{1, 0, 0} + Vec3{std::cos(kPi / 3), std::sin(kPi / 3), 0});
  SampleDomain in_ball;
  in_ball.points = {m + Vec3{-0.03, -0.02, 0}, m + Vec3{-0.01, -0.03, 0}, m + Vec3{-0.02, -0.01, 0}};
  CHECK_FALSE(fan.may_hold_apex(in_ball));
  // A piece of no area holds no point a dart could hit, even where it lies
  // under the star (clipping can leave such slivers along a ring edge).
  SampleDomain no_area;
  no_area.points = {{-0.1, -0.05, 0}, {0, 0, 0}, {0.1, 0.05, 0}};
  CHECK_FALSE(fan.may_hold_apex(no_area));
}

TEST_CASE("predicates: the hopeless-void verdict and pruning apply exactly when no new triangle may be obtuse", "[predicates]") {
  // A hexagon star whose centre sits near one ring edge: the triangle on
  // that edge is obtuse at the centre, the others are not.
  FlatMesh flat = regular_fan(6);
  flat.x[0] = 0.40;
  flat.y[0] = 0.23;
  CornerMesh mesh = CornerMesh::from_flat(flat);
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints strict(mesh, region, bounds(90, 0), AcceptMode::Strict);
  FanConstraints keep(mesh, region, bounds(90, 0), AcceptMode::NonWorsening);
  FanConstraints improve(mesh, region, bounds(90, 0), AcceptMode::Improving);
  REQUIRE(keep.old_obtuse() == 1);
  CHECK(strict.allowed_obtuse() == 0);
  CHECK(keep.allowed_obtuse() == 1);
  CHECK(improve.allowed_obtuse() == 0);
  CHECK(strict.can_rule_out());
  CHECK_FALSE(keep.can_rule_out());  // one obtuse triangle may stay
  CHECK(improve.can_rule_out());     // must leave none
  CHECK(strict.can_prune());
  CHECK(improve.can_prune());
  CHECK_FALSE(keep.can_prune());
  // Wider bounds than 90 degrees: no slab or ball argument holds.
  FanConstraints wide(mesh, region, bounds(100, 0), AcceptMode::Strict);
  CHECK_FALSE(wide.can_rule_out());
  CHECK_FALSE(wide.can_prune());
}

TEST_CASE("predicates: where the verdict rules a domain out, no point of it is acceptable", "[predicates][property]") {
  // Jittered stars, off-centre apexes and random domain triangles around
  // them: a false verdict must never hide an acceptable point (sampled), and
  // both verdicts must occur, so the check has something to check.
  RandomStream rng(7, 1);
  int met = 0, not_met = 0, ring_only = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 4 + trial % 5;
    FlatMesh flat;
    flat.add_vertex(0.4 * (rng.uniform() - 0.5), 0.4 * (rng.uniform() - 0.5), 0);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * (i + 0.6 * (rng.uniform() - 0.5)) / n, r = 0.5 + rng.uniform();
      flat.add_vertex(r * std::cos(a), r * std::sin(a), 0.2 * (rng.uniform() - 0.5));
    }
    for (int i = 0; i < n; ++i) flat.add_face(0, 1 + i, 1 + (i + 1) % n);
    CornerMesh mesh = CornerMesh::from_flat(flat);
    VoidRegion region;
    std::vector<int32_t> star;
    vertex_star(mesh, 0, star);
    if (!build_closed_void(mesh, star, region)) continue;
    FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
    SampleDomain domain;
    // Some domains lie well above or below the ring, where the fold wedge decides.
    const Vec3 c{1.2 * (rng.uniform() - 0.5), 1.2 * (rng.uniform() - 0.5), 0.6 * (rng.uniform() - 0.5)};
    for (int k = 0; k < 3; ++k)
      domain.points.push_back(c + Vec3{0.6 * (rng.uniform() - 0.5), 0.6 * (rng.uniform() - 0.5), 0.2 * rng.uniform()});
    // The ring-only verdict (every domain point is within 10 of the
    // centre) never rules out what the domain's verdict keeps.
    if (fan.convex_conditions_disjoint(10.0)) {
      ++ring_only;
      REQUIRE_FALSE(fan.may_hold_apex(domain));
    }
    if (fan.may_hold_apex(domain)) {
      ++met;
      continue;
    }
    ++not_met;
    const Vec3* p = domain.points.data();
    for (double u = 0; u <= 1; u += 0.05)
      for (double v = 0; u + v <= 1; v += 0.05) REQUIRE_FALSE(std::isfinite(fan.score(p[0] + u * (p[1] - p[0]) + v * (p[2] - p[0]))));
  }
  CHECK(met > 20);
  CHECK(not_met > 20);
  CHECK(ring_only > 20);
  CHECK(ring_only < not_met);  // it proves less than the domain's clipping
}

TEST_CASE("predicates: the ring-only verdict: slabs that share no point, without a surface", "[predicates]") {
  // A star whose ring is a parallelogram sheared so far that its bottom
  // edge's slab (0 <= x <= 1) and its top edge's (2 <= x <= 3) do not meet.
  FlatMesh flat;
  flat.add_vertex(1.5, 0.5, 0);
  flat.add_vertex(0, 0, 0);
  flat.add_vertex(1, 0, 0);
  flat.add_vertex(3, 1, 0);
  flat.add_vertex(2, 1, 0);
  for (int i = 0; i < 4; ++i) flat.add_face(0, 1 + i, 1 + (i + 1) % 4);
  CornerMesh mesh = CornerMesh::from_flat(flat);
  const VoidRegion region = star_of_centre(mesh);
  FanConstraints fan(mesh, region, bounds(90, 0), AcceptMode::Strict);
  REQUIRE(fan.can_rule_out());
  CHECK(fan.convex_conditions_disjoint(100.0));
  SampleDomain everywhere;
  everywhere.points = {{-50, -50, 0}, {50, -50, 0}, {0, 50, 0}};
  CHECK_FALSE(fan.may_hold_apex(everywhere));
  // Sheared less (top edge from x = 0.5 to 1.5): the slabs meet, and the
  // ring alone proves nothing.
  CornerMesh milder = CornerMesh::from_flat(flat);
  milder.x[3] = 1.5;
  milder.x[4] = 0.5;
  milder.x[0] = 0.75;
  FanConstraints fine(milder, star_of_centre(milder), bounds(90, 0), AcceptMode::Strict);
  CHECK_FALSE(fine.convex_conditions_disjoint(100.0));
  // A regular hexagon star: its centre passes every condition.
  CornerMesh hexagon = CornerMesh::from_flat(regular_fan(6));
  FanConstraints regular(hexagon, star_of_centre(hexagon), bounds(90, 0), AcceptMode::Strict);
  CHECK_FALSE(regular.convex_conditions_disjoint(100.0));
}

TEST_CASE("predicates: closest points on triangles and segments", "[predicates]") {
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  auto near = [](Vec3 p, Vec3 q) { return norm(p - q) < 1e-15; };
  CHECK(near(closest_point_on_triangle({0.2, 0.2, 5}, a, b, c), {0.2, 0.2, 0}));
  CHECK(near(closest_point_on_triangle({-1, -1, 0}, a, b, c), a));
  CHECK(near(closest_point_on_triangle({2, -0.5, 1}, a, b, c), b));
  CHECK(near(closest_point_on_triangle({0.5, -2, 0}, a, b, c), {0.5, 0, 0}));
  CHECK(near(closest_point_on_triangle({1, 1, 0}, a, b, c), {0.5, 0.5, 0}));
  CHECK(near(closest_point_on_segment({0.3, 4, 0}, a, b), {0.3, 0, 0}));
  CHECK(near(closest_point_on_segment({-3, 0, 0}, a, b), a));
}

TEST_CASE("predicates: surface index finds triangles and closest points", "[predicates]") {
  FlatMesh m = test::triangle_lattice(6, 6);
  SurfaceIndex index(m);
  std::vector<int32_t> near;
  index.triangles_near({2.2, 2.0, 0.0}, 0.3, near);
  CHECK_FALSE(near.empty());
  CHECK(near.size() < m.num_faces());
  auto cp = index.closest_point({2.2, 2.0, 0.7});
  CHECK(cp.distance == Approx(0.7));
  CHECK(cp.point.z == 0.0);
  // The lattice is open: its boundary is four sides long.
  CHECK(index.boundary_segments().size() / 2 == 2 * (5 + 5));
  CHECK(index.distance_to_boundary({0.1, 2.0, 0.0}) == Approx(0.1).margin(0.3));
}

TEST_CASE("predicates: the boundary index built on several threads gives the exact distance to the boundary",
          "[predicates]") {
  // A strip two vertices wide is nearly all boundary (10,000 segments), so
  // Embree splits the boundary BVH's build among TBB's threads, which call
  // the project's box function. Under TSan this is the hand-off
  // surface_index.cpp states (without it, reported at the first build).
  const FlatMesh m = test::triangle_lattice(2, 5001);
  tbb::task_arena arena(2);
  RandomStream rng(5, 1);
  for (int build = 0; build < 3; ++build) {
    arena.execute([&] {
      SurfaceIndex index(m);
      const auto& ends = index.boundary_segments();
      REQUIRE(ends.size() / 2 == 2 * 5000 + 2);
      for (int trial = 0; trial < 40; ++trial) {
        // About the strip: a vertex moved by up to 3 edge lengths.
        const Vec3 p = index.vertex(static_cast<int32_t>(rng.next() % m.num_vertices())) +
                       6.0 * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
        double brute = std::numeric_limits<double>::infinity();
        for (std::size_t s = 0; s < ends.size(); s += 2)
          brute = std::min(brute, norm(closest_point_on_segment(p, index.vertex(ends[s]), index.vertex(ends[s + 1])) - p));
        REQUIRE(index.distance_to_boundary(p) == brute);
      }
    });
  }
}

TEST_CASE("predicates: a repeated surface domain is the one computed afresh, for that surface only", "[predicates]") {
  // The domain is the input triangles under the ball, facing the normal.
  auto corners_in_ball = [](const FlatMesh& m, Vec3 c, double r) {
    std::vector<Vec3> expected;
    for (std::size_t t = 0; t < m.num_faces(); ++t) {
      const Vec3 a{m.x[m.faces[3 * t]], m.y[m.faces[3 * t]], 0}, b{m.x[m.faces[3 * t + 1]], m.y[m.faces[3 * t + 1]], 0},
          d{m.x[m.faces[3 * t + 2]], m.y[m.faces[3 * t + 2]], 0};
      if (norm(closest_point_on_triangle(c, a, b, d) - c) <= r) expected.insert(expected.end(), {a, b, d});
    }
    return expected;
  };
  auto same_points = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i].x == b[i].x && a[i].y == b[i].y && a[i].z == b[i].z)) return false;
    return true;
  };
  const Vec3 centre{0.05, 0.02, 0}, up{0, 0, 1};
  const double radius = 0.4;
  SampleDomain first, again;
  {
    const FlatMesh wide = regular_fan(6, 1.0);
    SurfaceIndex index(wide);
    surface_domain(index, centre, radius, up, first);
    surface_domain(index, centre, radius, up, again);
    CHECK(same_points(first.points, corners_in_ball(wide, centre, radius)));
    CHECK(same_points(again.points, first.points));
  }
  // Another surface, maybe at the same address, asked the same: its own
  // triangles (smaller ones here), not the ones remembered for the first.
  const FlatMesh narrow = regular_fan(12, 0.3);
  SurfaceIndex index(narrow);
  SampleDomain other;
  surface_domain(index, centre, radius, up, other);
  CHECK(same_points(other.points, corners_in_ball(narrow, centre, radius)));
  CHECK_FALSE(same_points(other.points, first.points));
}

TEST_CASE("predicates: a domain clipped to a cube is exactly its part inside the cube", "[predicates]") {
  auto area = [](const SampleDomain& d) {
    double a = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      a += 0.5 * norm(cross(d.points[3 * i + 1] - d.points[3 * i], d.points[3 * i + 2] - d.points[3 * i]));
    return a;
  };
  SampleDomain one;
  one.points = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  SampleDomain out;
  clip_to_cube(one, {0, 0, 0}, 1.0, out);  // the unit square of the triangle
  CHECK(area(out) == Approx(1.0).epsilon(1e-12));
  clip_to_cube(one, {0, 0, 0}, 5.0, out);  // wholly inside: unchanged
  REQUIRE(out.size() == 1);
  CHECK(area(out) == Approx(2.0).epsilon(1e-12));
  clip_to_cube(one, {10, 0, 0}, 1.0, out);  // wholly outside: nothing
  CHECK(out.size() == 0);

  // Random triangles about a unit cube: every clipped corner is in the cube
  // and in its triangle's plane, and the area kept is the share of uniform
  // points of the triangle that fall in the cube.
  RandomStream rng(7, 0, 0, 0);
  auto coordinate = [&] { return 3.0 * rng.uniform() - 1.5; };
  for (int trial = 0; trial < 40; ++trial) {
    SampleDomain tri;
    for (int k = 0; k < 3; ++k) tri.points.push_back({coordinate(), coordinate(), coordinate()});
    clip_to_cube(tri, {0, 0, 0}, 1.0, out);
    const Vec3 a = tri.points[0], n = normalized(cross(tri.points[1] - a, tri.points[2] - a));
    for (const Vec3& p : out.points) {
      CHECK(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= 1.0 + 1e-12);
      CHECK(std::abs(dot(p - a, n)) < 1e-12);
    }
    int inside = 0;
    constexpr int kSamples = 20000;
    for (int i = 0; i < kSamples; ++i) {
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      const Vec3 p = a + u * (tri.points[1] - a) + v * (tri.points[2] - a);
      inside += std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= 1.0;
    }
    const double whole = area(tri), share = static_cast<double>(inside) / kSamples;
    CHECK(std::abs(area(out) / whole - share) < 0.02);
  }
}

TEST_CASE("predicates: a closest-point search from a known ball finds what the full search finds", "[predicates]") {
  // A curved surface (the femur), query points off it, and as the bound
  // the distance to one of its vertices: the triangle, point and distance
  // must be exactly the full search's.
  const FlatMesh m = read_mesh(test::bundled("dr_femur.obj"));
  SurfaceIndex index(m);
  RandomStream rng(11, 3);
  const double scale = index.bbox_diagonal();
  for (int trial = 0; trial < 500; ++trial) {
    const int32_t v = static_cast<int32_t>(rng.next() % m.num_vertices());
    const Vec3 on = index.vertex(v);
    const Vec3 p = on + Vec3{0.02 * scale * (rng.uniform() - 0.5), 0.02 * scale * (rng.uniform() - 0.5),
                             0.02 * scale * (rng.uniform() - 0.5)};
    const auto full = index.closest_point(p);
    const auto bounded = index.closest_point(p, norm(on - p));
    REQUIRE(bounded.triangle == full.triangle);
    REQUIRE(bounded.point.x == full.point.x);
    REQUIRE(bounded.point.y == full.point.y);
    REQUIRE(bounded.point.z == full.point.z);
    REQUIRE(bounded.distance == full.distance);
  }
}

TEST_CASE("predicates: the random stream is keyed and uniform", "[predicates]") {
  RandomStream a(7, 1, 2, 3), b(7, 1, 2, 3), c(7, 1, 2, 4);
  bool differs = false;
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    double x = a.uniform();
    CHECK(x == b.uniform());
    differs = differs || x != c.uniform();
    REQUIRE(x >= 0.0);
    REQUIRE(x < 1.0);
    sum += x;
  }
  CHECK(differs);
  CHECK(sum / 10000 == Approx(0.5).margin(0.02));
}

TEST_CASE("predicates: valence counts the triangles at a vertex, capped on request", "[predicates]") {
  // 4 x 4 lattice: interior vertices have 6 triangles, boundary ones 1 to 3.
  const FlatMesh flat = test::triangle_lattice(4, 4);
  const CornerMesh mesh = CornerMesh::from_flat(flat);
  std::vector<int32_t> expected(static_cast<std::size_t>(mesh.vertex_slots()), 0);
  for (int32_t c = 0; c < static_cast<int32_t>(mesh.V.size()); ++c) ++expected[static_cast<std::size_t>(mesh.V[c])];
  std::vector<int32_t> corners;
  for (int32_t v = 0; v < mesh.vertex_slots(); ++v) {
    INFO("vertex " << v << (mesh.is_boundary_vertex(v) ? " (boundary)" : ""));
    mesh.corners_around(v, corners);
    CHECK(mesh.valence(v) == expected[static_cast<std::size_t>(v)]);
    CHECK(static_cast<int32_t>(corners.size()) == expected[static_cast<std::size_t>(v)]);
    for (int32_t cap = 1; cap <= 7; ++cap) CHECK(mesh.valence(v, cap) == std::min(cap, expected[static_cast<std::size_t>(v)]));
  }
}

TEST_CASE("predicates: the dart sampler's piece searches are std::upper_bound", "[predicates]") {
  RandomStream rng(7, 1, 2, 3);
  for (int n = 0; n <= 40; ++n) {
    // Nondecreasing, with runs of equal values (zero-measure pieces).
    std::vector<double> cumulative;
    double total = 0;
    for (int i = 0; i < n; ++i) cumulative.push_back(total += (rng.next() % 3 == 0) ? 0.0 : rng.uniform());
    std::vector<double> probes = {-1.0, 0.0, total, total + 1.0};
    for (double c : cumulative) probes.push_back(c);
    for (int k = 0; k < 50; ++k) probes.push_back(rng.uniform() * total);
    for (double r : probes) {
      INFO("n = " << n << ", r = " << r);
      const auto expected = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
      CHECK(pieces_at_or_below(cumulative, r) == expected);
    }
    // Four at a time, as the sampler searches a level's darts: each the same.
    while (probes.size() % 4 != 0) probes.push_back(0.5 * total);
    for (std::size_t k = 0; k < probes.size(); k += 4) {
      std::size_t found[4];
      pieces_at_or_below4(cumulative, &probes[k], 1, found);
      for (std::size_t j = 0; j < 4; ++j) {
        INFO("n = " << n << ", r = " << probes[k + j] << " (lane " << j << ")");
        CHECK(found[j] == pieces_at_or_below(cumulative, probes[k + j]));
      }
    }
  }
}

namespace {
// build_star_void(v) against build_closed_void(vertex_star(v)), field by
// field and bit for bit, for every vertex of `mesh` alive.
int64_t check_star_voids_agree(const CornerMesh& mesh) {
  int64_t built = 0;
  for (int32_t v = 0; v < mesh.vertex_slots(); ++v) {
    if (!mesh.vertex_alive(v)) continue;
    std::vector<int32_t> star;
    vertex_star(mesh, v, star);
    VoidRegion general, fast;
    const bool general_ok = build_closed_void(mesh, star, general);
    const bool fast_ok = build_star_void(mesh, v, fast);
    REQUIRE(fast_ok == general_ok);
    if (!general_ok) continue;
    ++built;
    REQUIRE(fast.faces == general.faces);
    REQUIRE(fast.interior == general.interior);
    REQUIRE(fast.ring == general.ring);
    REQUIRE(fast.outside == general.outside);
    REQUIRE(fast.closed == general.closed);
    REQUIRE(fast.inner_normal.size() == general.inner_normal.size());
    for (std::size_t i = 0; i < fast.inner_normal.size(); ++i) {
      REQUIRE(fast.inner_normal[i].x == general.inner_normal[i].x);
      REQUIRE(fast.inner_normal[i].y == general.inner_normal[i].y);
      REQUIRE(fast.inner_normal[i].z == general.inner_normal[i].z);
    }
  }
  return built;
}
}  // namespace

TEST_CASE("predicates: a vertex star's void is the general builder's void", "[predicates]") {
  SECTION("a lattice with a boundary, the cube (valence 3 to 6), the femur") {
    const CornerMesh lattice = CornerMesh::from_flat(test::triangle_lattice(6, 7));
    // Every vertex: a boundary vertex's star is a void too, with the vertex
    // on its ring (the general builder decides those).
    CHECK(check_star_voids_agree(lattice) == 6 * 7);
    const CornerMesh cube = CornerMesh::from_flat(test::unit_cube());
    CHECK(check_star_voids_agree(cube) == 8);
    const CornerMesh femur = CornerMesh::from_flat(read_mesh(test::bundled("dr_femur.obj")));
    CHECK(check_star_voids_agree(femur) > 1000);
  }
  SECTION("stars the engine made: a remeshed marching-cubes gyroid, reused slots included") {
    RemeshOptions options;
    options.quiet = true;
    options.threads = 1;
    Remesher remesher(generate::isosurface(generate::Shape::GyroidBall, 24, 3), options);
    FixedSchedule schedule;
    remesher.run(schedule);
    CHECK(check_star_voids_agree(remesher.mesh()) > 1000);
  }
  SECTION("not a plain star: a pillow of two triangles, a tetrahedron") {
    FlatMesh pillow;
    for (int v = 0; v < 3; ++v) pillow.add_vertex(v == 1, v == 2, 0);
    pillow.add_face(0, 1, 2);
    pillow.add_face(0, 2, 1);
    CHECK(check_star_voids_agree(CornerMesh::from_flat(pillow)) == 0);  // two triangles round each vertex
    FlatMesh tetrahedron;
    for (int v = 0; v < 4; ++v) tetrahedron.add_vertex(v == 1, v == 2, v == 3);
    for (const auto& f : {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) tetrahedron.add_face(f[0], f[1], f[2]);
    CHECK(check_star_voids_agree(CornerMesh::from_flat(tetrahedron)) == 4);
  }
}

TEST_CASE("predicates: a polygon covered by several balls together, and not", "[predicates]") {
  const Vec3 square[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Vec3 up{0, 0, 1};
  auto corner_balls = [&](double radius, double height) {
    std::vector<Ball> balls;
    for (const Vec3& c : square) balls.push_back({c + Vec3{0, 0, height}, radius * radius + height * height});
    return balls;
  };
  // Radius 0.75 about each corner: the centre is 0.707 from all four, an
  // edge's midpoint 0.5 from two; no ball alone holds the square.
  CHECK(polygon_covered_by_balls(square, 4, up, corner_balls(0.75, 0)));
  // Radius 0.7: the centre is left out.
  CHECK_FALSE(polygon_covered_by_balls(square, 4, up, corner_balls(0.7, 0)));
  // Balls centred off the plane cut it in the same disks.
  CHECK(polygon_covered_by_balls(square, 4, up, corner_balls(0.75, 0.3)));
  CHECK_FALSE(polygon_covered_by_balls(square, 4, up, corner_balls(0.7, -0.3)));
  // Three of the four leave the corner of the fourth.
  std::vector<Ball> three = corner_balls(0.75, 0);
  three.pop_back();
  CHECK_FALSE(polygon_covered_by_balls(square, 4, up, three));
  // A ball that does not reach the plane covers nothing.
  CHECK_FALSE(polygon_covered_by_balls(square, 4, up, {{{0.5, 0.5, 2.0}, 1.0}}));

  // Sound on random triangles and balls: when it says covered, no sampled
  // point of the triangle is outside every ball.
  RandomStream rng(5, 9);
  int said_covered = 0, said_not = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Vec3 tri[3];
    for (Vec3& p : tri) p = {rng.uniform(), rng.uniform(), 0.2 * rng.uniform()};
    const Vec3 plane = cross(tri[1] - tri[0], tri[2] - tri[0]);
    if (!(norm(plane) > 1e-3)) continue;
    std::vector<Ball> balls;
    const int count = 2 + static_cast<int>(rng.next() % 6);
    for (int k = 0; k < count; ++k) {
      const double r = 0.2 + 0.5 * rng.uniform();
      balls.push_back({{rng.uniform(), rng.uniform(), 0.2 * rng.uniform()}, r * r});
    }
    if (!polygon_covered_by_balls(tri, 3, (1.0 / norm(plane)) * plane, balls)) {
      ++said_not;
      continue;
    }
    ++said_covered;
    for (double u = 0; u <= 1; u += 0.02)
      for (double v = 0; u + v <= 1; v += 0.02) {
        const Vec3 p = tri[0] + u * (tri[1] - tri[0]) + v * (tri[2] - tri[0]);
        bool inside = false;
        for (const Ball& b : balls) inside = inside || norm2(p - b.center) < b.radius2;
        REQUIRE(inside);
      }
  }
  CHECK(said_covered > 100);
  CHECK(said_not > 100);
}
