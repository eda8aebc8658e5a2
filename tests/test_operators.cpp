// Each operator on hand-made configurations: it succeeds where a good sample
// exists, keeps the corner table valid and the new triangles inside the
// bounds, and where no sample can exist it fails leaving the mesh
// bit-identical.
#include <catch2/catch.hpp>
#include <algorithm>
#include <limits>
#include <array>
#include <cmath>
#include <memory>

#include "generate/implicit_shapes.h"
#include "io/read_mesh.h"
#include "kernels/boundary_removal.h"
#include "kernels/edge_flip.h"
#include "kernels/operator.h"
#include "kernels/wedge_injection.h"
#include "mesh/corner_mesh_integrity.h"
#include "mesh/degrees.h"
#include "operator_bench.h"
#include "test_support.h"

using namespace ninety;

namespace {

using Bench = test::OperatorBench;

int64_t bad_count(const CornerMesh& m, double cos_max) {
  int64_t n = 0;
  for (int32_t t = 0; t < m.face_slots(); ++t)
    if (m.face_alive(t) && is_bad_triangle(position(m, m.V[3 * t]), position(m, m.V[3 * t + 1]),
                                           position(m, m.V[3 * t + 2]), cos_max))
      ++n;
  return n;
}

// Square grid whose centre vertex (index 4) has exactly four neighbours, all
// at right angles: no position of it can make four apex angles below 90.
FlatMesh four_valent_centre() {
  FlatMesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.add_vertex(i, j, 0);
  // Cells split by the diagonal that avoids the centre.
  m.add_face(0, 1, 3);
  m.add_face(1, 4, 3);
  m.add_face(1, 2, 5);
  m.add_face(1, 5, 4);
  m.add_face(3, 4, 7);
  m.add_face(3, 7, 6);
  m.add_face(4, 5, 7);
  m.add_face(5, 8, 7);
  return m;
}

// A 5 x 5 grid whose centre vertex (12) has four right-angled neighbours
// and whose link vertices all lie inside the grid.
FlatMesh four_valent_centre_inside() {
  FlatMesh m;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) m.add_vertex(i, j, 0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int32_t a = 5 * j + i, b = a + 1, c = a + 5, d = a + 6;
      // The four cells at the centre take the diagonal that avoids it.
      if ((i == 1 && j == 1) || (i == 2 && j == 2)) {
        m.add_face(a, b, c);
        m.add_face(b, d, c);
      } else {
        m.add_face(a, b, d);
        m.add_face(a, d, c);
      }
    }
  return m;
}

// A low square pyramid z = -0.15 (|x| + |y|) over [-3, 3]^2, as a fine grid
// of spacing 0.25: the input surface of the joint relocation tests. Near its
// apex a 4-valent vertex's apex angles sum to about 355 degrees, so it can
// be non-obtuse there, but only while its link's diagonals stay nearly
// perpendicular.
double pyramid_height(double x, double y) { return -0.15 * (std::fabs(x) + std::fabs(y)); }
FlatMesh pyramid_surface() {
  FlatMesh m;
  const int n = 25;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -3 + 0.25 * i, y = -3 + 0.25 * j;
      m.add_vertex(x, y, pyramid_height(x, y));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int32_t a = n * j + i, b = a + 1, c = a + n, d = a + n + 1;
      m.add_face(a, b, d);
      m.add_face(a, d, c);
    }
  return m;
}

// The 5 x 5 unit grid centred on the pyramid's apex, each cell split by the
// diagonal that keeps its right angles acute on the pyramid's faces; the
// centre (12) is 4-valent. Two of its link vertices are pushed half a cell
// along the grid (to nodes of the surface), 13 up and 7 left: the link's
// diagonals then cross at about 62 degrees, the centre's best lone position
// leaves an angle of 105 degrees (grid search), and no lone relocation of a
// vertex of the centre's obtuse triangle (7, 12, 13) succeeds.
FlatMesh skewed_four_valent_on_pyramid() {
  FlatMesh m;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) m.add_vertex(i - 2.0, j - 2.0, 0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int32_t a = 5 * j + i, b = a + 1, c = a + 5, d = a + 6;
      if ((i - 1.5) * (j - 1.5) > 0) {
        m.add_face(a, b, c);
        m.add_face(b, d, c);
      } else {
        m.add_face(a, b, d);
        m.add_face(a, d, c);
      }
    }
  m.y[13] += 0.5;
  m.x[7] -= 0.5;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) m.z[v] = pyramid_height(m.x[v], m.y[v]);
  return m;
}

}  // namespace

TEST_CASE("operators: relocation moves a displaced vertex back to good triangles", "[operators]") {
  FlatMesh f = test::triangle_lattice(7, 7);
  const int32_t v = 3 * 7 + 3;
  f.x[v] += 0.42;
  f.y[v] += 0.12;
  Bench b(f);
  const int64_t before = bad_count(b.mesh, b.bounds.cos_max);
  REQUIRE(before > 0);
  auto ctx = b.context();
  RandomStream rng(1, 0);
  REQUIRE(relocate_vertex(ctx, v, AcceptMode::Strict, rng));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
  CHECK(b.mesh.z[v] == 0.0);  // on the input surface
  CHECK(b.mesh.live_vertices() == static_cast<int32_t>(f.num_vertices()));
}

namespace {

// The smallest angle, in degrees, of the triangles around vertex v.
double star_smallest_angle(const CornerMesh& mesh, int32_t v) {
  std::vector<int32_t> corners;
  mesh.corners_around(v, corners);
  double smallest = 180;
  for (int32_t c : corners) {
    const int32_t t = CornerMesh::face_of(c);
    double a[3];
    triangle_angles(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]), position(mesh, mesh.V[3 * t + 2]), a);
    smallest = std::min({smallest, a[0], a[1], a[2]});
  }
  return smallest;
}

// The vertices across the ring edges of v's star: the apexes of the
// triangles just outside it.
std::vector<int32_t> outside_apexes(const FlatMesh& f, int32_t v) {
  const CornerMesh m = CornerMesh::from_flat(f);
  std::vector<int32_t> corners, apexes;
  m.corners_around(v, corners);
  for (int32_t c : corners) apexes.push_back(m.V[m.O[c]]);  // the corner at v faces a ring edge
  return apexes;
}

}  // namespace

TEST_CASE("operators: a strict relocation takes its seed at once when it is no worse than its surroundings",
          "[operators]") {
  // The ring of v is a regular hexagon, so its centroid (the seed) makes six
  // equilateral triangles; one triangle outside the ring is made worse.
  FlatMesh f = test::triangle_lattice(7, 7);
  const int32_t v = 3 * 7 + 3;
  const Vec3 lattice_point{f.x[v], f.y[v], f.z[v]};
  f.x[v] += 0.42;
  f.y[v] += 0.12;
  const int32_t far = outside_apexes(f, v).front();
  f.x[far] += 0.15;
  Bench b(f);
  auto ctx = b.context();
  RandomStream rng(1, 0);
  REQUIRE(relocate_vertex(ctx, v, AcceptMode::Strict, rng));
  CHECK(ctx.darts == 1);  // the seed alone
  CHECK(norm(position(b.mesh, v) - lattice_point) < 1e-12);
  CHECK(star_smallest_angle(b.mesh, v) > 60 - 1e-9);
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
}

TEST_CASE("operators: a strict relocation whose seed is worse than its surroundings throws darts for a better point",
          "[operators]") {
  // Stretched along x, the lattice's triangles have angles of 54.2, 54.2
  // and 71.6 degrees, and so has the star the seed (the ring's centroid)
  // makes; the triangles outside the ring are made equilateral.
  FlatMesh f = test::triangle_lattice(9, 9);
  for (auto& x : f.x) x *= 1.25;
  const int32_t v = 4 * 9 + 4;
  const Vec3 lattice_point{f.x[v], f.y[v], f.z[v]};
  const CornerMesh lattice = CornerMesh::from_flat(f);
  std::vector<int32_t> corners;
  lattice.corners_around(v, corners);
  for (int32_t c : corners) {
    // The apex across ring edge (a, b), moved to make (a, b, apex) equilateral.
    const int32_t a = lattice.V[CornerMesh::next(c)], b = lattice.V[CornerMesh::prev(c)];
    const int32_t apex = lattice.V[lattice.O[c]];
    const Vec3 pa = position(lattice, a), pb = position(lattice, b), e = pb - pa;
    const Vec3 out{e.y, -e.x, 0};  // the ring runs counter-clockwise: outward is to its right
    const Vec3 p = 0.5 * (pa + pb) + (std::sqrt(3.0) / 2) * out;
    f.x[apex] = p.x;
    f.y[apex] = p.y;
  }
  f.x[v] += 0.5;
  f.y[v] += 0.1;
  Bench b(f);
  auto ctx = b.context();
  // The seed: the lattice point, whose star's smallest angle is 54.2 degrees.
  const double seed_smallest = std::atan2(std::sqrt(3.0) / 2, 0.625) * kDegreesPerRadian;
  RandomStream rng(1, 0);
  REQUIRE(relocate_vertex(ctx, v, AcceptMode::Strict, rng));
  CHECK(ctx.darts > 1);
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
  // The best of the seed and the darts: never worse than the seed.
  CHECK(star_smallest_angle(b.mesh, v) >= seed_smallest - 1e-9);
  CHECK(norm(position(b.mesh, v) - lattice_point) > 0);
}

TEST_CASE("operators: a relocation hopeless under one fold bound is tried again under a wider one", "[operators]") {
  // A hexagon star whose centre stands 50 degrees above its ring, over a
  // flat input: every point of the input folds each new triangle 50
  // degrees from the removed one. Hopeless under the 40-degree bound (and
  // remembered so by this thread); a 65-degree bound, as escalated attempts
  // use, must get its own verdict, or the result would depend on which
  // thread tried the star first.
  auto hexagon = [](double centre_height) {
    FlatMesh m;
    m.add_vertex(0, 0, centre_height);
    for (int i = 0; i < 6; ++i) m.add_vertex(std::cos(kPi * i / 3), std::sin(kPi * i / 3), 0);
    for (int i = 0; i < 6; ++i) m.add_face(0, 1 + i, 1 + (i + 1) % 6);
    return m;
  };
  const double apothem = std::cos(kPi / 6);
  Bench b(hexagon(apothem * std::tan(50 * kRadiansPerDegree)), hexagon(0), 0.0);
  test::Snapshot before(b.mesh);
  {
    auto ctx = b.context();
    RandomStream rng(1, 0);
    CHECK_FALSE(relocate_vertex(ctx, 0, AcceptMode::Strict, rng));
    CHECK(before.same_as(b.mesh));
  }
  b.bounds.fold_angle = 65;
  b.bounds.finalize();
  auto ctx = b.context();
  RandomStream rng(1, 0);
  REQUIRE(relocate_vertex(ctx, 0, AcceptMode::Strict, rng));
  CHECK(b.mesh.z[0] == 0.0);  // on the flat input
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
}

TEST_CASE("operators: relocation of a right-angled 4-valent vertex fails and changes nothing", "[operators]") {
  Bench b(four_valent_centre());
  test::Snapshot before(b.mesh);
  auto ctx = b.context();
  RandomStream rng(1, 0);
  CHECK_FALSE(relocate_vertex(ctx, 4, AcceptMode::Strict, rng));
  CHECK(before.same_as(b.mesh));
  CHECK(ctx.darts > 0);  // it did try
}

TEST_CASE("operators: a pull steps straight to an acceptable target", "[operators]") {
  FlatMesh f = test::triangle_lattice(7, 7);
  const int32_t v = 3 * 7 + 3;
  const Vec3 home{f.x[v], f.y[v], f.z[v]};
  f.x[v] += 0.42;
  f.y[v] += 0.12;
  Bench b(f);
  const int64_t before = bad_count(b.mesh, b.bounds.cos_max);
  auto ctx = b.context();
  REQUIRE(pull_vertex(ctx, v, home, [](Vec3) { return 0.0; }));
  // The whole step is acceptable: the vertex lands on the target itself.
  CHECK(position(b.mesh, v).x == home.x);
  CHECK(position(b.mesh, v).y == home.y);
  CHECK(b.mesh.z[v] == 0.0);
  CHECK(bad_count(b.mesh, b.bounds.cos_max) <= before);
  CHECK(check_corner_mesh(b.mesh).empty());
}

TEST_CASE("operators: a pull that would make things worse, or is refused, changes nothing", "[operators]") {
  {
    // Any move of the right-angled 4-valent centre makes an apex angle obtuse.
    Bench b(four_valent_centre());
    test::Snapshot before(b.mesh);
    auto ctx = b.context();
    CHECK_FALSE(pull_vertex(ctx, 4, position(b.mesh, 4) + Vec3{0.2, 0.1, 0}, [](Vec3) { return 0.0; }));
    CHECK(before.same_as(b.mesh));
  }
  {
    FlatMesh f = test::triangle_lattice(7, 7);
    const int32_t v = 3 * 7 + 3;
    const Vec3 home{f.x[v], f.y[v], f.z[v]};
    f.x[v] += 0.42;
    Bench b(f);
    test::Snapshot before(b.mesh);
    auto ctx = b.context();
    const double refuse = -std::numeric_limits<double>::infinity();
    CHECK_FALSE(pull_vertex(ctx, v, home, [&](Vec3) { return refuse; }));
    CHECK(before.same_as(b.mesh));
    CHECK(ctx.darts == 4);  // the four steps were tried
  }
}

TEST_CASE("operators: ejection merges two vertices into one", "[operators]") {
  // Two interior vertices u (8) and w (9) inside an octagon that one vertex
  // near the centre can fan into eight acute triangles. (In a regular
  // lattice ejection cannot succeed: the common neighbours turn flat.)
  FlatMesh f;
  const double ring[8][2] = {{0, 1.2}, {-1.3, 0.9}, {-1.6, 0}, {-1.3, -0.9}, {0, -1.2}, {1.3, -0.9}, {1.6, 0}, {1.3, 0.9}};
  for (const auto& p : ring) f.add_vertex(p[0], p[1], 0);
  f.add_vertex(-0.5, 0, 0);
  f.add_vertex(0.5, 0, 0);
  for (int i = 0; i < 4; ++i) f.add_face(8, i, i + 1);
  f.add_face(8, 4, 9);
  f.add_face(8, 9, 0);
  for (int i = 4; i < 7; ++i) f.add_face(9, i, i + 1);
  f.add_face(9, 7, 0);
  Bench b(f);
  const int32_t u = 8, w = 9;
  auto ctx = b.context();
  RandomStream rng(2, 0);
  const int32_t faces = b.mesh.live_faces(), verts = b.mesh.live_vertices();
  REQUIRE(eject_edge(ctx, u, w, AcceptMode::Strict, rng));
  CHECK(b.mesh.live_faces() == faces - 2);
  CHECK(b.mesh.live_vertices() == verts - 1);
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
}

TEST_CASE("operators: ejection refuses a boundary vertex and changes nothing", "[operators]") {
  Bench b(test::triangle_lattice(5, 5));
  test::Snapshot before(b.mesh);
  auto ctx = b.context();
  RandomStream rng(2, 0);
  CHECK_FALSE(eject_edge(ctx, 0, 1, AcceptMode::Strict, rng));
  CHECK(before.same_as(b.mesh));
}

TEST_CASE("operators: injection splits an obtuse triangle with its neighbours", "[operators]") {
  // A regular pentagon fanned from P0: t = (P0, P1, P2) has 108 degrees at
  // P1. Injecting one vertex near the centre makes five acute triangles.
  FlatMesh f;
  for (int i = 0; i < 5; ++i) f.add_vertex(std::cos(2 * kPi * i / 5), std::sin(2 * kPi * i / 5), 0);
  f.add_face(0, 1, 2);
  f.add_face(0, 2, 3);
  f.add_face(0, 3, 4);
  Bench b(f);
  REQUIRE(bad_count(b.mesh, b.bounds.cos_max) == 2);
  auto ctx = b.context();
  RandomStream rng(3, 0);
  bool injected = false;
  for (const auto& faces : injection_face_sets(b.mesh, 0, true)) {
    test::Snapshot before(b.mesh);
    if (inject_into(ctx, faces, AcceptMode::Strict, rng)) {
      injected = true;
      break;
    }
    CHECK(before.same_as(b.mesh));  // each failed void left the mesh as it was
  }
  REQUIRE(injected);
  CHECK(b.mesh.live_vertices() == 6);
  CHECK(b.mesh.live_faces() == 5);
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
  CHECK(check_corner_mesh(b.mesh).empty());
}

TEST_CASE("operators: injection into a flat trapezoid fails and changes nothing", "[operators]") {
  // Three lattice triangles in a row: the middle ring vertex has a straight
  // angle, which two new triangles cannot share with both below 90.
  FlatMesh f;
  const double h = std::sqrt(3.0) / 2;
  f.add_vertex(0, 0, 0);
  f.add_vertex(1, 0, 0);
  f.add_vertex(2, 0, 0);
  f.add_vertex(0.5, h, 0);
  f.add_vertex(1.5, h, 0);
  f.add_face(0, 1, 3);
  f.add_face(1, 4, 3);
  f.add_face(1, 2, 4);
  Bench b(f);
  test::Snapshot before(b.mesh);
  auto ctx = b.context();
  RandomStream rng(4, 0);
  CHECK_FALSE(inject_into(ctx, {0, 1, 2}, AcceptMode::Strict, rng));
  CHECK(before.same_as(b.mesh));
}

TEST_CASE("operators: attractor ejection and repeller injection leave a failed attempt untouched",
          "[operators]") {
  Bench b(four_valent_centre());
  auto ctx = b.context();
  for (Operator op : {Operator::AttractorEjection, Operator::RepellerInjection}) {
    for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
      test::Snapshot before(b.mesh);
      RandomStream rng(5, static_cast<uint64_t>(t));
      if (!apply_operator(op, ctx, t, rng)) CHECK(before.same_as(b.mesh));
      CHECK(check_corner_mesh(b.mesh).empty());
    }
  }
}

TEST_CASE("operators: an attractor or repeller attempt keeps pulls that leave fewer bad triangles around the ring",
          "[operators]") {
  // A marching-cubes sphere: half its triangles obtuse, in clusters. The
  // pulls of an attractor or repeller attempt are non-worsening moves; when
  // they leave fewer bad triangles around the ring, they are kept even if
  // the triangle tried stays bad; a failure still changes nothing.
  Bench b(generate::isosurface(generate::Shape::Sphere, 14, 3));
  auto ctx = b.context();
  int kept_with_t_bad = 0, successes = 0;
  for (Operator op : {Operator::AttractorEjection, Operator::RepellerInjection}) {
    for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
      if (!b.mesh.face_alive(t) || !is_bad_triangle(position(b.mesh, b.mesh.V[3 * t]), position(b.mesh, b.mesh.V[3 * t + 1]),
                                                     position(b.mesh, b.mesh.V[3 * t + 2]), b.bounds.cos_max))
        continue;
      const int64_t bad_before = bad_count(b.mesh, b.bounds.cos_max);
      test::Snapshot before(b.mesh);
      RandomStream rng(7, static_cast<uint64_t>(t));
      if (apply_operator(op, ctx, t, rng)) {
        ++successes;
        const int64_t bad_after = bad_count(b.mesh, b.bounds.cos_max);
        CHECK(bad_after <= bad_before);  // a pull may fix t and turn a neighbour bad
        if (b.mesh.face_alive(t) && is_bad_triangle(position(b.mesh, b.mesh.V[3 * t]), position(b.mesh, b.mesh.V[3 * t + 1]),
                                                    position(b.mesh, b.mesh.V[3 * t + 2]), b.bounds.cos_max)) {
          ++kept_with_t_bad;
          CHECK(bad_after < bad_before);  // kept only for fewer bad triangles
        }
      } else {
        CHECK(before.same_as(b.mesh));
      }
      CHECK(check_corner_mesh(b.mesh).empty());
    }
  }
  CHECK(successes > 0);
  CHECK(kept_with_t_bad > 0);  // the kept pulls are exercised
}

TEST_CASE("operators: flip-then-relocate gives a 4-valent vertex a fifth neighbour", "[operators]") {
  // The right-angled 4-valent centre, pushed off the middle: its triangles
  // turn obtuse and no relocation alone can fix them (four apex angles that
  // sum to 360 degrees). One flip of an edge of its link makes it 5-valent.
  FlatMesh f = four_valent_centre_inside();
  const int32_t centre = 12;
  f.x[centre] = 2.12;
  f.y[centre] = 2.05;
  Bench b(f);
  const int64_t before = bad_count(b.mesh, 0.0);
  REQUIRE(before > 0);
  int32_t bad = -1;  // (a right angle is not obtuse)
  for (int32_t t = 0; t < b.mesh.face_slots() && bad < 0; ++t)
    if (is_bad_triangle(position(b.mesh, b.mesh.V[3 * t]), position(b.mesh, b.mesh.V[3 * t + 1]),
                        position(b.mesh, b.mesh.V[3 * t + 2]), 0.0))
      bad = t;
  auto ctx = b.context();
  {
    test::Snapshot untouched(b.mesh);
    RandomStream rng(1, 0);
    CHECK_FALSE(relocate_vertex(ctx, centre, AcceptMode::Strict, rng));
    CHECK(untouched.same_as(b.mesh));
  }
  RandomStream rng(1, 1);
  REQUIRE(flip_then_relocate(ctx, bad, rng));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, 0.0) == 0);
  CHECK(b.mesh.valence(centre) == 5);
  CHECK(b.mesh.z[centre] == 0.0);
  CHECK(b.mesh.live_faces() == 32);
}

TEST_CASE("operators: a failed flip-then-relocate or assisted relocation leaves the mesh bit-identical",
          "[operators]") {
  // With a 59 degree floor every new triangle would have to be nearly
  // equilateral, which the ring's edges of length 1 and sqrt 2 forbid: every
  // flip and every neighbour's move tried must be undone.
  FlatMesh f = four_valent_centre_inside();
  f.x[12] = 2.12;
  f.y[12] = 2.05;
  Bench b(f, 59.0);
  auto ctx = b.context();
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
    test::Snapshot before(b.mesh);
    RandomStream rng(3, static_cast<uint64_t>(t));
    CHECK_FALSE(flip_then_relocate(ctx, t, rng));
    CHECK(before.same_as(b.mesh));
    CHECK_FALSE(assisted_relocation(ctx, t, 6, rng));
    CHECK(before.same_as(b.mesh));
  }
}

// The 5 x 5 grid with vertex 8 pushed toward the diagonal 7-13 of its cell:
// triangle (7, 8, 13) turns obtuse at 8, and the other diagonal, 8-12,
// makes both triangles of the cell acute (smallest angle 45 degrees, from
// 21.8 before).
FlatMesh grid_with_a_flippable_cell() {
  FlatMesh f = four_valent_centre_inside();
  f.x[8] = 2.7;
  f.y[8] = 1.3;
  return f;
}

int32_t face_with(const CornerMesh& m, int32_t a, int32_t b, int32_t c) {
  for (int32_t t = 0; t < m.face_slots(); ++t) {
    if (!m.face_alive(t)) continue;
    const std::array<int32_t, 3> v{m.V[3 * t], m.V[3 * t + 1], m.V[3 * t + 2]};
    if (std::count(v.begin(), v.end(), a) + std::count(v.begin(), v.end(), b) + std::count(v.begin(), v.end(), c) == 3)
      return t;
  }
  return -1;
}

TEST_CASE("operators: a flip across the obtuse angle fixes the triangle and moves no vertex", "[operators]") {
  Bench b(grid_with_a_flippable_cell());
  const int32_t t = face_with(b.mesh, 7, 8, 13);
  REQUIRE(t >= 0);
  REQUIRE(is_bad_triangle(position(b.mesh, 7), position(b.mesh, 8), position(b.mesh, 13), 0.0));
  const int64_t before = bad_count(b.mesh, 0.0);
  const std::vector<double> x = b.mesh.x, y = b.mesh.y, z = b.mesh.z;
  auto ctx = b.context();
  REQUIRE(flip_fixes(ctx, t));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(b.mesh.x == x);
  CHECK(b.mesh.y == y);
  CHECK(b.mesh.z == z);
  // The cell now has the diagonal 8-12; its two triangles are acute.
  const int32_t n1 = face_with(b.mesh, 7, 8, 12), n2 = face_with(b.mesh, 8, 13, 12);
  REQUIRE(n1 >= 0);
  REQUIRE(n2 >= 0);
  CHECK(face_with(b.mesh, 7, 8, 13) < 0);
  for (int32_t f : {n1, n2}) {
    double angles[3];
    triangle_angles(position(b.mesh, b.mesh.V[3 * f]), position(b.mesh, b.mesh.V[3 * f + 1]),
                    position(b.mesh, b.mesh.V[3 * f + 2]), angles);
    for (double a : angles) {
      CHECK(a < 90.0);
      CHECK(a > 44.9);
    }
  }
  CHECK(bad_count(b.mesh, 0.0) == before - 1);
  CHECK(b.mesh.valence(12) == 5);
  // The relocation operator tries this flip first.
  Bench again(grid_with_a_flippable_cell());
  auto ctx2 = again.context();
  RandomStream rng(1, 0);
  REQUIRE(apply_operator(Operator::Relocation, ctx2, face_with(again.mesh, 7, 8, 13), rng));
  CHECK(again.mesh.x == x);
  CHECK(face_with(again.mesh, 7, 8, 12) >= 0);
}

namespace {
// flip_fixes refuses triangle t of b's mesh and leaves the mesh bit-identical.
void check_flip_refused(Bench& b, int32_t t) {
  test::Snapshot untouched(b.mesh);
  auto ctx = b.context();
  CHECK_FALSE(flip_fixes(ctx, t));
  CHECK(untouched.same_as(b.mesh));
}
}  // namespace

TEST_CASE("operators: a flip whose triangles would break a bound changes nothing", "[operators]") {
  SECTION("the new triangles' 45 degree angles are below a 50 degree floor") {
    Bench b(grid_with_a_flippable_cell(), 50.0);
    check_flip_refused(b, face_with(b.mesh, 7, 8, 13));
  }
  SECTION("the other diagonal would be obtuse too") {
    // 8 pushed into the circle on the diameter 7-12 too (still on its side
    // of 7-13): the flipped cell would be obtuse at 8 as well.
    FlatMesh f = four_valent_centre_inside();
    f.x[8] = 2.45;
    f.y[8] = 1.4;
    Bench b(f);
    REQUIRE(is_bad_triangle(position(b.mesh, 7), position(b.mesh, 8), position(b.mesh, 13), 0.0));
    check_flip_refused(b, face_with(b.mesh, 7, 8, 13));
  }
  SECTION("an edge on the boundary has nothing to flip with") {
    FlatMesh f = four_valent_centre_inside();
    f.y[1] = 0.45;  // triangle (0, 1, 6) obtuse at 1, its long edge 0-6 inside, but 0 has two triangles only
    Bench b(f);
    const int32_t t = face_with(b.mesh, 0, 1, 6);
    REQUIRE(t >= 0);
    check_flip_refused(b, t);
  }
}

TEST_CASE("operators: a two-triangle vertex on a straight boundary is removed", "[operators]") {
  // Vertex 1 sits on the straight bottom edge with two triangles, whose
  // angles at it sum to 180 degrees: one of them is obtuse wherever it
  // slides. Removing it leaves the acute triangle (0, 2, 3).
  auto strip = [](double x3, double y3) {
    FlatMesh f;
    f.add_vertex(0, 0, 0);
    f.add_vertex(1, 0, 0);
    f.add_vertex(2, 0, 0);
    f.add_vertex(x3, y3, 0);
    f.add_face(0, 1, 3);
    f.add_face(1, 2, 3);
    return f;
  };
  {
    Bench b(strip(1.1, 1.4));
    REQUIRE(bad_count(b.mesh, 0.0) == 1);
    auto ctx = b.context();
    RandomStream rng(2, 0);
    REQUIRE(remove_boundary_vertex(ctx, 1, rng));
    CHECK(check_corner_mesh(b.mesh).empty());
    CHECK(b.mesh.live_faces() == 1);
    CHECK(b.mesh.live_vertices() == 3);
    CHECK(bad_count(b.mesh, 0.0) == 0);
  }
  {
    // Here the merged triangle would be obtuse too: refused, nothing changed.
    Bench b(strip(1.1, 0.9));
    test::Snapshot before(b.mesh);
    auto ctx = b.context();
    RandomStream rng(2, 0);
    CHECK_FALSE(remove_boundary_vertex(ctx, 1, rng));
    CHECK_FALSE(remove_boundary_vertex(ctx, 0, rng));  // one triangle only
    CHECK(before.same_as(b.mesh));
  }
  {
    // Pinned (a seam end or split copy of the repair): never removed, on
    // trial or for good, though it would be otherwise.
    Bench b(strip(1.1, 1.4));
    b.mesh.pinned.assign(static_cast<std::size_t>(b.mesh.vertex_slots()), 0);
    b.mesh.pinned[1] = 1;
    test::Snapshot before(b.mesh);
    auto ctx = b.context();
    RandomStream rng(2, 0);
    CHECK_FALSE(remove_boundary_vertex(ctx, 1, rng));
    BoundaryRemovalRecord record;
    CHECK_FALSE(remove_boundary_vertex_on_trial(b.mesh, 1, record));
    CHECK(before.same_as(b.mesh));
  }
}

TEST_CASE("operators: a boundary vertex slides along the boundary, corners stay", "[operators]") {
  // A strip whose bottom boundary vertex 2 is pushed sideways: sliding it
  // back along the straight bottom edge repairs its triangles.
  FlatMesh f = test::triangle_lattice(3, 6);
  f.x[2] += 0.6;
  Bench b(f);
  REQUIRE(bad_count(b.mesh, b.bounds.cos_max) > 0);
  auto ctx = b.context();
  RandomStream rng(6, 0);
  REQUIRE(relocate_vertex(ctx, 2, AcceptMode::Strict, rng));
  CHECK(b.mesh.y[2] == 0.0);  // still on the bottom boundary line
  CHECK(b.mesh.x[2] > 1.0);
  CHECK(b.mesh.x[2] < 3.0);
  // A corner of the strip never moves.
  test::Snapshot before(b.mesh);
  CHECK_FALSE(relocate_vertex(ctx, 0, AcceptMode::Strict, rng));
  CHECK(before.same_as(b.mesh));
}

TEST_CASE("operators: joint relocation repairs a 4-valent vertex that no lone relocation can", "[operators]") {
  Bench b(skewed_four_valent_on_pyramid(), pyramid_surface(), 0.0);
  const int64_t before = bad_count(b.mesh, 0.0);
  REQUIRE(before > 0);
  REQUIRE(b.mesh.valence(12) == 4);
  auto ctx = b.context();
  // The obtuse triangle (7, 12, 13) at the centre.
  int32_t bad = -1;
  for (int32_t t = 0; t < b.mesh.face_slots() && bad < 0; ++t) {
    std::array<int32_t, 3> v{b.mesh.V[3 * t], b.mesh.V[3 * t + 1], b.mesh.V[3 * t + 2]};
    std::sort(v.begin(), v.end());
    if (v == std::array<int32_t, 3>{7, 12, 13}) bad = t;
  }
  REQUIRE(bad >= 0);
  REQUIRE(is_bad_triangle(position(b.mesh, 7), position(b.mesh, 12), position(b.mesh, 13), 0.0));
  for (int32_t v : {7, 12, 13}) {
    test::Snapshot untouched(b.mesh);
    RandomStream rng(1, static_cast<uint64_t>(v));
    INFO("lone relocation of " << v);
    CHECK_FALSE(relocate_vertex(ctx, v, AcceptMode::Strict, rng));
    CHECK(untouched.same_as(b.mesh));
  }
  // Every seed commits a strict improvement; some clear the mesh.
  int cleared = 0;
  for (uint64_t seed = 0; seed < 4; ++seed) {
    Bench run(skewed_four_valent_on_pyramid(), pyramid_surface(), 0.0);
    auto c = run.context();
    RandomStream rng(seed, 1);
    REQUIRE(joint_relocation(c, bad, 1, rng));
    CHECK(check_corner_mesh(run.mesh).empty());
    const int64_t after = bad_count(run.mesh, 0.0);
    CHECK(after < before);
    cleared += after == 0;
    CHECK(run.mesh.valence(12) == 4);  // no topology change
    CHECK(run.mesh.live_faces() == 32);
    for (int32_t v = 0; v < run.mesh.vertex_slots(); ++v)
      CHECK(run.surface->closest_point(position(run.mesh, v)).distance < 1e-12);  // on the pyramid
  }
  CHECK(cleared > 0);
}

TEST_CASE("operators: a failed joint relocation leaves the mesh bit-identical", "[operators]") {
  {
    // Planar: a 4-valent vertex's apex angles sum to exactly 360 degrees, so
    // no move of it and its ring can bring all four under the bound. With
    // the centre pushed along a diagonal exactly one of its triangles is
    // obtuse (the grid's right angles are not), so the count cannot drop:
    // every attempt searches, fails and restores every position.
    FlatMesh f = four_valent_centre_inside();
    f.x[12] = 2.1;
    f.y[12] = 2.1;
    for (int depth : {1, 2}) {
      Bench b(f);
      REQUIRE(bad_count(b.mesh, 0.0) == 1);
      auto ctx = b.context();
      for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
        test::Snapshot before(b.mesh);
        RandomStream rng(4, static_cast<uint64_t>(t));
        CHECK_FALSE(joint_relocation(ctx, t, depth, rng));
        CHECK(before.same_as(b.mesh));
      }
      CHECK(ctx.darts > 0);  // it did search
    }
  }
  {
    // The pyramid configuration with a 59 degree floor: every triangle there
    // is below it, so none may change.
    Bench b(skewed_four_valent_on_pyramid(), pyramid_surface(), 59.0);
    auto ctx = b.context();
    for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
      test::Snapshot before(b.mesh);
      RandomStream rng(3, static_cast<uint64_t>(t));
      CHECK_FALSE(joint_relocation(ctx, t, 2, rng));
      CHECK(before.same_as(b.mesh));
    }
  }
}

namespace {
// The last obtuse triangle of a planar mesh with holes (see the data file):
// triangle 0, with a two-triangle vertex on the straight boundary whose
// inner neighbour has five triangles.
struct Survivor {
  int32_t rigid = -1, inner = -1, boundary = -1;  // boundary: its other boundary vertex, if any
  explicit Survivor(const CornerMesh& m) {
    for (int k = 0; k < 3; ++k) {
      const int32_t v = m.V[k];
      if (!m.is_boundary_vertex(v))
        inner = v;
      else
        (m.valence(v) == 2 ? rigid : boundary) = v;
    }
  }
};
// The smallest angle of the whole generated mesh, the floor of its run.
constexpr double kSurvivorFloor = 4.345;

// The mesh-boundary vertices and where they are.
std::vector<std::pair<int32_t, Vec3>> boundary_positions(const CornerMesh& m) {
  std::vector<std::pair<int32_t, Vec3>> out;
  for (int32_t v = 0; v < m.vertex_slots(); ++v)
    if (m.vertex_alive(v) && m.is_boundary_vertex(v)) out.emplace_back(v, position(m, v));
  return out;
}

// What a committed repair of a planar survivor must keep: every angle at or
// above the floor, every triangle facing up, the boundary vertices exactly
// where they were (but for at most `removed` of them, taken out of a straight
// stretch), no new boundary vertex, and the moved ones on the plane.
void check_planar_repair(const CornerMesh& m, const std::vector<std::pair<int32_t, Vec3>>& boundary_before,
                         double floor, int removed = 0) {
  double lo = 180;
  for (int32_t t = 0; t < m.face_slots(); ++t) {
    if (!m.face_alive(t)) continue;
    double a[3];
    triangle_angles(position(m, m.V[3 * t]), position(m, m.V[3 * t + 1]), position(m, m.V[3 * t + 2]), a);
    lo = std::min({lo, a[0], a[1], a[2]});
    CHECK(face_normal(m, t).z > 0);  // orientation kept
  }
  CHECK(lo >= floor);
  int gone = 0;
  for (const auto& [v, q] : boundary_before) {
    if (!m.vertex_alive(v)) {
      ++gone;
      continue;
    }
    CHECK(m.is_boundary_vertex(v));
    const Vec3 p = position(m, v);
    CHECK((p.x == q.x && p.y == q.y && p.z == q.z));
  }
  CHECK(gone == removed);
  CHECK(boundary_positions(m).size() == boundary_before.size() - static_cast<std::size_t>(gone));
  for (int32_t v = 0; v < m.vertex_slots(); ++v)
    if (m.vertex_alive(v)) CHECK(m.z[v] == 0.0);
}

// The survivor of a cut-out planar mesh: its only bad triangle, face 0,
// with a rigid (two-triangle) boundary vertex and an inner one.
Survivor survivor_of(const CornerMesh& m) {
  REQUIRE(bad_count(m, 0.0) == 1);
  REQUIRE(is_bad_triangle(position(m, m.V[0]), position(m, m.V[1]), position(m, m.V[2]), 0.0));
  const Survivor s(m);
  REQUIRE(s.rigid >= 0);
  REQUIRE(s.inner >= 0);
  return s;
}

// Valence transfer on the survivor (face 0) of `f`, whose boundary
// neighbour has three triangles and inner neighbour `inner_valence`, with
// random streams 1 to 16: each failure must leave the mesh bit-identical,
// each success give the rigid vertex its third triangle, hold every bound
// and pass `check(mesh, survivor)`, which returns how many boundary
// vertices the repair may have removed. Returns how many streams succeeded.
template <class Check>
int transfer_over_streams(const FlatMesh& f, double floor, int32_t inner_valence, const Check& check) {
  int successes = 0;
  for (uint64_t stream = 1; stream <= 16; ++stream) {
    INFO("stream " << stream);
    Bench b(f, floor);
    const Survivor s = survivor_of(b.mesh);
    REQUIRE(b.mesh.valence(s.boundary) == 3);
    REQUIRE(b.mesh.valence(s.inner) == inner_valence);
    const auto boundary_before = boundary_positions(b.mesh);
    test::Snapshot before(b.mesh);
    auto ctx = b.context();
    RandomStream rng(stream, 0);
    if (!valence_transfer(ctx, 0, rng)) {
      CHECK(before.same_as(b.mesh));
      continue;
    }
    ++successes;
    CHECK(check_corner_mesh(b.mesh).empty());
    CHECK(bad_count(b.mesh, 0.0) == 0);
    CHECK(b.mesh.valence(s.rigid) == 3);  // the rigid vertex got its third triangle
    const int removed = check(b.mesh, s);
    check_planar_repair(b.mesh, boundary_before, floor, removed);
  }
  return successes;
}
}  // namespace

TEST_CASE("operators: valence transfer repairs a two-triangle boundary vertex beside a five-valent one",
          "[operators]") {
  const FlatMesh f = read_mesh(test::bundled("planar_survivor.obj"));
  // The floor of the run it came from: that mesh's smallest angle.
  Bench b(f, kSurvivorFloor);
  const Survivor s = survivor_of(b.mesh);
  REQUIRE(b.mesh.valence(s.inner) == 5);
  // No move the engine had applies: the lone moves and the removal fail.
  {
    auto ctx = b.context();
    ctx.wide_voids = true;
    test::Snapshot before(b.mesh);
    RandomStream rng(1, 0);
    CHECK_FALSE(relocate_vertex(ctx, s.rigid, AcceptMode::Strict, rng));
    CHECK_FALSE(remove_boundary_vertex(ctx, s.rigid, rng));
    CHECK_FALSE(flip_then_relocate(ctx, 0, rng, 6));
    CHECK(before.same_as(b.mesh));
  }
  const auto boundary_before = boundary_positions(b.mesh);
  auto ctx = b.context();
  RandomStream rng(1, 0);
  REQUIRE(valence_transfer(ctx, 0, rng));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, 0.0) == 0);
  CHECK(b.mesh.valence(s.rigid) == 3);  // the rigid vertex got its third triangle
  CHECK(b.mesh.valence(s.inner) >= 5);  // and its neighbour did not become rigid
  CHECK(b.mesh.live_faces() == static_cast<int32_t>(f.num_faces()));  // flips only
  check_planar_repair(b.mesh, boundary_before, kSurvivorFloor);
}

TEST_CASE("operators: a failed valence transfer leaves the mesh bit-identical", "[operators]") {
  const FlatMesh f = read_mesh(test::bundled("planar_survivor.obj"));
  SECTION("a floor that the flipped triangles break") {
    // With a 30 degree floor the thin triangles by the boundary (12 degrees)
    // lie below it and may not change: every attempt fails, all is undone.
    Bench b(f, 30.0);
    auto ctx = b.context();
    test::Snapshot before(b.mesh);
    RandomStream rng(1, 0);
    CHECK_FALSE(valence_transfer(ctx, 0, rng));
    CHECK(before.same_as(b.mesh));
  }
  SECTION("a bound no joint move reaches") {
    // All changed triangles under 65 degrees: the search runs and gives up.
    Bench b(f, kSurvivorFloor);
    b.bounds.max_angle = 65;
    b.bounds.finalize();
    auto ctx = b.context();
    test::Snapshot before(b.mesh);
    RandomStream rng(1, 0);
    CHECK_FALSE(valence_transfer(ctx, 0, rng));
    CHECK(before.same_as(b.mesh));
    CHECK(ctx.darts > 0);  // it did search
  }
  SECTION("nothing obtuse") {
    // The lattice's corners have one or two triangles, but no triangle is bad.
    Bench b(test::triangle_lattice(4, 4));
    auto ctx = b.context();
    test::Snapshot before(b.mesh);
    RandomStream rng(1, 0);
    for (int32_t t = 0; t < b.mesh.face_slots(); ++t) CHECK_FALSE(valence_transfer(ctx, t, rng));
    CHECK(before.same_as(b.mesh));
  }
}

TEST_CASE("operators: valence transfer gives a triangle back to both ends of the flipped edge", "[operators]") {
  // The survivor's rigid vertex (two triangles, straight boundary) has two
  // link edges. Flipping the one to its boundary neighbour with three
  // triangles leaves that neighbour and the five-valent inner vertex both
  // rigid; the other is refused a compensation that makes the boundary
  // neighbour rigid. Only compensating both ends repairs it, and then the
  // joint move succeeds for some random streams (about 2 in 5); where it
  // fails, removing the boundary neighbour instead repairs it: each success
  // must hold every bound, each failure leave the mesh as it was.
  const FlatMesh f = read_mesh(test::bundled("planar_survivor_both_needy.obj"));
  constexpr double kFloor = 3.8745;  // the smallest angle of the generated mesh
  const int successes = transfer_over_streams(f, kFloor, 5, [&](const CornerMesh& m, const Survivor& s) {
    CHECK(m.valence(s.inner) >= 5);  // the inner end of the flipped edge did not become rigid
    // The boundary end got its triangle back by a flip, or went (its two
    // triangles made one) where the joint move after the flips failed.
    const bool removed = !m.vertex_alive(s.boundary);
    if (removed) {
      CHECK(m.live_faces() == static_cast<int32_t>(f.num_faces()) - 1);
      CHECK(m.live_vertices() == static_cast<int32_t>(f.num_vertices()) - 1);
    } else {
      CHECK(m.valence(s.boundary) >= 3);
      CHECK(m.live_faces() == static_cast<int32_t>(f.num_faces()));  // flips only
    }
    return removed ? 1 : 0;
  });
  CHECK(successes >= 12);  // 16 of 16 since the removal; 2 in 5 with flips alone
}

TEST_CASE("operators: valence transfer removes the boundary neighbour that no flip can give a triangle back",
          "[operators]") {
  // The survivor of data/planar_survivor_six_valent.obj: a two-triangle
  // vertex on the straight boundary (90.0001 degrees), its inner neighbour
  // with six triangles, its boundary neighbour with three. Flipping the
  // link edge to that neighbour leaves it with two, and every flip of its
  // own link would leave a third vertex short; removing it instead (its two
  // triangles made one) lets the joint move repair the rigid vertex.
  const FlatMesh f = read_mesh(test::bundled("planar_survivor_six_valent.obj"));
  constexpr double kFloor = 4.345030575275722;  // the smallest angle of the generated mesh
  const int successes = transfer_over_streams(f, kFloor, 6, [&](const CornerMesh& m, const Survivor& s) {
    CHECK_FALSE(m.vertex_alive(s.boundary));
    CHECK(m.live_faces() == static_cast<int32_t>(f.num_faces()) - 1);
    CHECK(m.live_vertices() == static_cast<int32_t>(f.num_vertices()) - 1);
    return 1;
  });
  CHECK(successes >= 12);  // 16 of 16 when it was added
}

namespace {
// A boundary corner a = 0 of 120 degrees covered by one triangle (0, 1, 2),
// with a fan round its boundary neighbour 2 beyond the edge (1, 2): the
// vertices 3 and 4 past 1. `far` is vertex 4.
FlatMesh wide_corner(Vec3 far) {
  FlatMesh f;
  f.add_vertex(0, 0, 0);
  f.add_vertex(1, 0, 0);
  f.add_vertex(-0.5, std::sqrt(3.0) / 2, 0);
  f.add_vertex(1.2, 1.0, 0);
  f.add_vertex(far.x, far.y, far.z);
  f.add_face(0, 1, 2);
  f.add_face(2, 1, 3);
  f.add_face(2, 3, 4);
  return f;
}
}  // namespace

TEST_CASE("operators: wedge injection splits a wide boundary corner covered by one triangle", "[operators]") {
  // No move of a corner can fix its angle, and injection into t with one
  // neighbour gives the new vertex four triangles; the wedge (0, 1, 3, 4, 2)
  // round vertex 2 gives it five, and the corner two triangles of 60-ish.
  Bench b(wide_corner({0.5, 1.8, 0}));
  REQUIRE(bad_count(b.mesh, b.bounds.cos_max) == 1);
  const auto sets = wedge_face_sets(b.mesh, 0);
  REQUIRE(sets.size() == 1);
  CHECK(sets[0] == std::vector<int32_t>{0, 1, 2});
  const Vec3 corner = position(b.mesh, 0);
  auto ctx = b.context();
  RandomStream rng(7, 0);
  REQUIRE(wedge_injection(ctx, 0, rng));
  CHECK(check_corner_mesh(b.mesh).empty());
  CHECK(bad_count(b.mesh, b.bounds.cos_max) == 0);
  CHECK(b.mesh.live_vertices() == 6);
  CHECK(b.mesh.live_faces() == 5);
  // The corner stays where it was, on the boundary, now with two triangles.
  CHECK(position(b.mesh, 0).x == corner.x);
  CHECK(position(b.mesh, 0).y == corner.y);
  CHECK(b.mesh.is_boundary_vertex(0));
  CHECK(b.mesh.valence(0) == 2);
  const test::MeshAngles angles = test::measure_angles(b.mesh, b.bounds.cos_max);
  CHECK(angles.bad == 0);
  CHECK(angles.min_angle > 0);
  // The new vertex is inside, on the (planar) input surface.
  const int32_t p = b.mesh.vertex_slots() - 1;
  CHECK_FALSE(b.mesh.is_boundary_vertex(p));
  CHECK(b.mesh.z[p] == 0.0);
}

TEST_CASE("operators: wedge injection refuses a wedge whose vertex has a straight angle, leaving the mesh as it was",
          "[operators]") {
  // The far vertex 4 on the line from the corner through vertex 2: the
  // wedge's angle at 2 is 180 degrees, which two new triangles cannot split
  // with both below 90, and 2 is a boundary vertex (it does not move).
  const Vec3 u{-0.5, std::sqrt(3.0) / 2, 0};
  Bench b(wide_corner(2.0 * u));
  REQUIRE(largest_angle_corner(b.mesh, 0) == 0);
  REQUIRE(wedge_face_sets(b.mesh, 0).size() == 1);
  test::Snapshot before(b.mesh);
  auto ctx = b.context();
  for (uint64_t s = 1; s <= 8; ++s) {
    RandomStream rng(s, 0);
    CHECK_FALSE(wedge_injection(ctx, 0, rng));
    CHECK(before.same_as(b.mesh));
  }
}

TEST_CASE("operators: wedge injection splits a triangle with its three vertices on a nearly straight boundary",
          "[operators]") {
  // Triangle (0, 1, 2) lies along the boundary, 177 degrees at 0 (the
  // boundary turns 3 degrees there, below the 30 of a fixed corner); the
  // fan round 2 beyond its inner edge (1, 2) is the wedge.
  FlatMesh f;
  f.add_vertex(0, 0, 0);                                           // 0
  f.add_vertex(1, 0, 0);                                           // 1
  f.add_vertex(-std::cos(3 * kRadiansPerDegree), std::sin(3 * kRadiansPerDegree), 0);  // 2
  f.add_vertex(1.0, 1.0, 0);                                       // 3
  f.add_vertex(0.0, 1.4, 0);                                       // 4
  f.add_vertex(-1.1, 1.0, 0);                                      // 5
  f.add_face(0, 1, 2);
  f.add_face(2, 1, 3);
  f.add_face(2, 3, 4);
  f.add_face(2, 4, 5);
  Bench b(f);
  REQUIRE(largest_angle_corner(b.mesh, 0) == 0);
  const Vec3 middle = position(b.mesh, 0);
  auto ctx = b.context();
  RandomStream rng(11, 0);
  REQUIRE(wedge_injection(ctx, 0, rng));
  CHECK(check_corner_mesh(b.mesh).empty());
  // The triangle along the boundary is gone: its 177 degrees are split in two.
  double worst = 0;
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
    if (!b.mesh.face_alive(t)) continue;
    double a[3];
    triangle_angles(position(b.mesh, b.mesh.V[3 * t]), position(b.mesh, b.mesh.V[3 * t + 1]),
                    position(b.mesh, b.mesh.V[3 * t + 2]), a);
    for (int32_t k = 0; k < 3; ++k)
      if (b.mesh.V[3 * t + k] == 0) worst = std::max(worst, a[k]);
  }
  CHECK(worst <= 90.0);
  // Every triangle of the new vertex is within the bounds.
  const int32_t p = b.mesh.vertex_slots() - 1;
  int32_t around_p = 0;
  for (int32_t t = 0; t < b.mesh.face_slots(); ++t) {
    if (!b.mesh.face_alive(t) || (b.mesh.V[3 * t] != p && b.mesh.V[3 * t + 1] != p && b.mesh.V[3 * t + 2] != p))
      continue;
    ++around_p;
    CHECK_FALSE(is_bad_triangle(position(b.mesh, b.mesh.V[3 * t]), position(b.mesh, b.mesh.V[3 * t + 1]),
                                position(b.mesh, b.mesh.V[3 * t + 2]), b.bounds.cos_max));
  }
  CHECK(around_p >= 5);
  CHECK(b.mesh.valence(0) == 2);
  CHECK(position(b.mesh, 0).x == middle.x);
  CHECK(position(b.mesh, 0).y == middle.y);
  CHECK(b.mesh.is_boundary_vertex(0));
}
