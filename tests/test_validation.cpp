// Tests of validate_mesh: every kind of rejection names the element.
#include <catch2/catch.hpp>
#include <limits>
#include <string>

#include "mesh/input_error.h"
#include "quality/mesh_validation.h"

using namespace ninety;

namespace {

// The unit cube, outward counter-clockwise faces; vertex = x + 2y + 4z.
FlatMesh unit_cube() {
  FlatMesh m;
  for (int v = 0; v < 8; ++v) m.add_vertex(v & 1, (v >> 1) & 1, (v >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.add_face(q[0], q[1], q[2]);
    m.add_face(q[0], q[2], q[3]);
  }
  return m;
}

std::string error_of(const FlatMesh& mesh) {
  try {
    validate_mesh(mesh, "model.obj");
  } catch (const InputError& e) { return e.what(); }
  return "";
}

}  // namespace

TEST_CASE("validation: a closed cube and an open triangle pass", "[validation]") {
  CHECK_NOTHROW(validate_mesh(unit_cube(), "cube"));
  FlatMesh triangle;
  triangle.add_vertex(0, 0, 0);
  triangle.add_vertex(1, 0, 0);
  triangle.add_vertex(0, 1, 0);
  triangle.add_vertex(5, 5, 5);  // isolated vertices are allowed
  triangle.add_face(0, 1, 2);
  CHECK_NOTHROW(validate_mesh(triangle, "triangle"));
}

TEST_CASE("validation: non-manifold edge", "[validation]") {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0.5, 1, 0);
  m.add_vertex(0.5, -1, 0);
  m.add_vertex(0.5, 0, 1);
  m.add_face(0, 1, 2);
  m.add_face(1, 0, 3);
  m.add_face(0, 1, 4);  // a fin on edge (0, 1)
  CHECK_THAT(
      error_of(m),
      Catch::Equals("model.obj: edge (0, 1) is shared by 3 faces (0, 1, 2): non-manifold edge"));
}

TEST_CASE("validation: inconsistent orientation", "[validation]") {
  FlatMesh m = unit_cube();
  std::swap(m.faces[1], m.faces[2]);  // flip face 0 (0 2 3) to (0 3 2)
  const std::string e = error_of(m);
  CHECK_THAT(e, Catch::StartsWith("model.obj: edge (") &&
                    Catch::Contains("is used in the same direction by faces 0 and") &&
                    Catch::Contains("inconsistent orientation") && Catch::Contains("in all)"));
}

TEST_CASE("validation: zero-area faces", "[validation]") {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(2, 0, 0);
  m.add_face(0, 1, 2);
  m.add_face(0, 1, 3);  // collinear: exactly zero area
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: face 1 (vertices 0 1 3): zero area"));

  SECTION("relative to the bounding box") {
    FlatMesh sliver = m;
    sliver.faces.resize(3);
    sliver.add_vertex(0.5, 1e-15, 0);  // area 5e-16, bbox diagonal^2 = 5
    sliver.add_face(1, 0, 4);          // below face 0, sharing edge (0, 1) consistently
    CHECK_THAT(error_of(sliver), Catch::Contains("face 1 (vertices 1 0 4): zero area"));
    sliver.y[4] = 1e-9;  // thin but a real triangle
    CHECK(error_of(sliver).empty());
  }
  SECTION("counted") {
    m.add_vertex(3, 0, 0);
    m.add_face(0, 3, 4);
    CHECK_THAT(error_of(m), Catch::EndsWith("zero area (2 zero-area faces in all)"));
  }
}

TEST_CASE("validation: non-manifold vertex", "[validation]") {
  FlatMesh m;  // two triangles touching at vertex 0 only: a bow tie
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(1, 1, 0);
  m.add_vertex(-1, 0, 0);
  m.add_vertex(-1, -1, 0);
  m.add_face(0, 1, 2);
  m.add_face(0, 3, 4);
  CHECK_THAT(
      error_of(m),
      Catch::Equals("model.obj: vertex 0 joins 2 separate fans of faces: non-manifold vertex"));
}

TEST_CASE("validation: NaN coordinate, bad index, repeated vertex, no faces", "[validation]") {
  FlatMesh m = unit_cube();
  m.z[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: vertex 5: coordinate is NaN or infinite"));

  m = unit_cube();
  m.faces[7] = 8;
  CHECK_THAT(error_of(m), Catch::Contains("model.obj: face 2 (vertices 4 8 7): vertex index 8 "
                                          "out of range (8 vertices)"));
  m = unit_cube();
  m.faces[4] = m.faces[3];
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: face 1 (vertices 0 0 1): repeated vertex"));

  CHECK_THAT(error_of(FlatMesh{}), Catch::Equals("model.obj: mesh has no faces"));
}
