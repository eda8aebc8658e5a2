// Tests of compute_stats and its JSON / text renderings.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mesh/degrees.h"
#include "quality/angles.h"
#include "quality/mesh_stats.h"
#include "test_support.h"

using namespace ninety;
using test::unit_cube;

namespace {

// A grid of n x m quads (two triangles each) on a torus: closed, genus 1.
FlatMesh torus(int n, int m) {
  FlatMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * kPi * i / n, v = 2 * kPi * j / m;
      t.add_vertex((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      t.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return t;
}

}  // namespace

TEST_CASE("stats: angles of a triangle", "[stats]") {
  const auto a =
      triangle_angles(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0));
  CHECK(a[0] == Approx(90));
  CHECK(a[1] == Approx(45));
  CHECK(a[2] == Approx(45));
  CHECK_FALSE(is_obtuse(a));
  CHECK(is_obtuse(a, 89.0));
  CHECK(is_obtuse(90.001));
  CHECK_FALSE(is_obtuse(90.0 + 1e-12));
  // Nearly flat: acos would lose this, atan2 keeps it.
  const auto flat = triangle_angles(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                    Eigen::Vector3d(0.5, 1e-12, 0));
  CHECK(flat[0] == Approx(2e-12 * kDegreesPerRadian).epsilon(1e-6));
  CHECK(corner_angle_deg(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0),
                         Eigen::Vector3d(1, 0, 0)) == 0);
}

TEST_CASE("stats: closed cube", "[stats]") {
  const MeshStats s = compute_stats(unit_cube());
  CHECK(s.vertices == 8);
  CHECK(s.faces == 12);
  CHECK(s.edges == 18);
  CHECK(s.isolated_vertices == 0);
  CHECK(s.boundary_edges == 0);
  CHECK(s.boundary_loops == 0);
  CHECK(s.non_manifold_edges == 0);
  CHECK(s.inconsistent_edges == 0);
  CHECK(s.non_manifold_vertices == 0);
  CHECK(s.components == 1);
  CHECK(s.euler_characteristic == 2);
  CHECK(s.genus == 0);
  CHECK(s.obtuse == 0);
  CHECK(s.min_angle == Approx(45));
  CHECK(s.max_angle == Approx(90));
  CHECK(s.bbox_diagonal == Approx(std::sqrt(3.0)));
  REQUIRE(s.angle_histogram.size() == 18);
  CHECK(s.angle_histogram[4] == 24);  // the 45-degree corners
  // 90 may round to just below or above; either way it is one of two bins.
  CHECK(s.angle_histogram[8] + s.angle_histogram[9] == 12);
}

TEST_CASE("stats: a single right triangle", "[stats]") {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(7, 7, 7);  // isolated
  m.add_face(0, 1, 2);
  MeshStats s = compute_stats(m);
  CHECK(s.faces == 1);
  CHECK(s.isolated_vertices == 1);
  CHECK(s.boundary_edges == 3);
  CHECK(s.boundary_loops == 1);
  CHECK(s.components == 1);
  CHECK(s.euler_characteristic == 1);  // the isolated vertex does not count
  CHECK(s.genus == 0);
  CHECK(s.obtuse == 0);
  CHECK(s.obtuse_percent == 0);
  CHECK(s.max_angle == Approx(90));
  s = compute_stats(m, 80.0);
  CHECK(s.obtuse == 1);
  CHECK(s.obtuse_percent == 100);
}

TEST_CASE("stats: open square strip has one boundary loop", "[stats]") {
  FlatMesh m;  // three unit squares in a row, two triangles each
  for (int i = 0; i <= 3; ++i) {
    m.add_vertex(i, 0, 0);  // 2i
    m.add_vertex(i, 1, 0);  // 2i + 1
  }
  for (int i = 0; i < 3; ++i) {
    m.add_face(2 * i, 2 * i + 2, 2 * i + 3);
    m.add_face(2 * i, 2 * i + 3, 2 * i + 1);
  }
  const MeshStats s = compute_stats(m);
  CHECK(s.edges == 13);
  CHECK(s.boundary_edges == 8);
  CHECK(s.boundary_loops == 1);
  CHECK(s.components == 1);
  CHECK(s.euler_characteristic == 1);
  CHECK(s.genus == 0);
}

TEST_CASE("stats: open cylinder, torus, two components, a fin", "[stats]") {
  SECTION("cylinder: two boundary loops, genus 0") {
    FlatMesh m;
    const int n = 6;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      m.add_vertex(std::cos(a), std::sin(a), 0);
      m.add_vertex(std::cos(a), std::sin(a), 1);
    }
    for (int i = 0; i < n; ++i) {
      const int a = 2 * i, b = 2 * ((i + 1) % n);
      m.add_face(a, b, b + 1);
      m.add_face(a, b + 1, a + 1);
    }
    const MeshStats s = compute_stats(m);
    CHECK(s.boundary_loops == 2);
    CHECK(s.euler_characteristic == 0);
    CHECK(s.genus == 0);
  }
  SECTION("torus: genus 1") {
    const MeshStats s = compute_stats(torus(6, 5));
    CHECK(s.boundary_edges == 0);
    CHECK(s.euler_characteristic == 0);
    CHECK(s.genus == 1);
  }
  SECTION("two cubes: two components, genus 0") {
    FlatMesh m = unit_cube();
    const FlatMesh c = unit_cube();
    for (std::size_t v = 0; v < 8; ++v) m.add_vertex(c.x[v] + 3, c.y[v], c.z[v]);
    for (int32_t i : c.faces) m.faces.push_back(i + 8);
    const MeshStats s = compute_stats(m);
    CHECK(s.components == 2);
    CHECK(s.euler_characteristic == 4);
    CHECK(s.genus == 0);
  }
  SECTION("a fin: one non-manifold edge") {
    FlatMesh m;
    m.add_vertex(0, 0, 0);
    m.add_vertex(1, 0, 0);
    m.add_vertex(0.5, 1, 0);
    m.add_vertex(0.5, -1, 0);
    m.add_vertex(0.5, 0, 1);
    m.add_face(0, 1, 2);
    m.add_face(1, 0, 3);
    m.add_face(0, 1, 4);
    const MeshStats s = compute_stats(m);
    CHECK(s.non_manifold_edges == 1);
    CHECK(s.boundary_edges == 6);
  }
}

TEST_CASE("stats: JSON and text renderings", "[stats]") {
  const MeshStats s = compute_stats(unit_cube());
  const nlohmann::json j = stats_to_json(s);
  CHECK(j.at("faces") == 12);
  CHECK(j.at("genus") == 0.0);
  CHECK(j.at("angle_histogram").size() == 18);
  CHECK(j.at("angle_histogram")[4] == 24);
  CHECK(j.at("bbox_diagonal").get<double>() == Approx(std::sqrt(3.0)));
  const std::string text = stats_to_text(s);
  CHECK_THAT(text, Catch::Contains("faces") && Catch::Contains("genus") &&
                       Catch::Contains("[ 40,  50)") && Catch::Contains("[170, 180]"));
}

// Found by ASan (scripts/ci_sanitizers.sh): the angles were computed before
// the indices were checked, reading positions past the end of the arrays.
// With an index this large the read also crashes a build without ASan.
TEST_CASE("stats: a face indexing a missing vertex is refused before any position is read", "[stats]") {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_face(0, 1, INT32_MAX);
  CHECK_THROWS_AS(compute_stats(m), std::invalid_argument);
}
