// Tests of validate_mesh: every kind of rejection names the element, counting
// faces and vertices from 1 (and saying so), and, given the readers' face
// lines, the line of the face at fault.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_validation.h"
#include "test_support.h"

using namespace ninety;
using test::unit_cube;

namespace {

std::string error_of(const FlatMesh& mesh) {
  try {
    validate_mesh(mesh, "model.obj");
  } catch (const InputError& e) { return e.what(); }
  return "";
}

// Reads `text` as the file `name` and validates it with its face lines.
std::string file_error_of(const std::string& text, const std::string& name) {
  try {
    std::vector<int32_t> lines;
    const FlatMesh mesh = read_mesh_buffer(text.data(), text.size(), name, &lines);
    REQUIRE(lines.size() == mesh.num_faces());
    validate_mesh(mesh, name, &lines);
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
      Catch::Equals("model.obj: edge (1, 2) is shared by 3 faces (1, 2 and 3): non-manifold edge"
                    " (faces and vertices numbered from 1)"));
}

TEST_CASE("validation: inconsistent orientation", "[validation]") {
  FlatMesh m = unit_cube();
  std::swap(m.faces[1], m.faces[2]);  // flip face 0 (0 2 3) to (0 3 2)
  const std::string e = error_of(m);
  CHECK_THAT(e, Catch::StartsWith("model.obj: edge (") &&
                    Catch::Contains("is used in the same direction by faces 1 and") &&
                    Catch::Contains("inconsistent orientation") &&
                    Catch::EndsWith("in all; faces and vertices numbered from 1)"));
}

TEST_CASE("validation: zero-area faces", "[validation]") {
  FlatMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(2, 0, 0);
  m.add_face(0, 1, 2);
  m.add_face(0, 1, 3);  // collinear: exactly zero area
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: face 2 (vertices 1 2 4): zero area"
                                        " (faces and vertices numbered from 1)"));

  SECTION("relative to the bounding box") {
    FlatMesh sliver = m;
    sliver.faces.resize(3);
    sliver.add_vertex(0.5, 1e-15, 0);  // area 5e-16, bbox diagonal^2 = 5
    sliver.add_face(1, 0, 4);          // below face 0, sharing edge (0, 1) consistently
    CHECK_THAT(error_of(sliver), Catch::Contains("face 2 (vertices 2 1 5): zero area"));
    sliver.y[4] = 1e-9;  // thin but a real triangle
    CHECK(error_of(sliver).empty());
  }
  SECTION("counted") {
    m.add_vertex(3, 0, 0);
    m.add_face(0, 3, 4);
    CHECK_THAT(error_of(m), Catch::EndsWith("zero area (2 zero-area faces in all; faces and "
                                            "vertices numbered from 1)"));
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
  CHECK_THAT(error_of(m),
             Catch::Equals("model.obj: vertex 1 joins 2 separate fans of faces (through faces 1 "
                           "and 2): non-manifold vertex (faces and vertices numbered from 1)"));

  SECTION("three fans") {
    m.add_vertex(0, 1, 1);
    m.add_vertex(0, -1, 1);
    m.add_face(0, 5, 6);
    CHECK_THAT(error_of(m), Catch::StartsWith("model.obj: vertex 1 joins 3 separate fans of "
                                              "faces (through faces 1, 2 and 3)"));
  }
  SECTION("each fan named by its first face") {
    m.add_vertex(0, 1, 0);
    m.add_face(0, 2, 5);  // joins the fan of (0 1 2) across edge (0, 2)
    // Make it the second face, so the other fan's only face is the third.
    for (int k = 3; k < 6; ++k) std::swap(m.faces[k], m.faces[k + 3]);
    CHECK_THAT(error_of(m), Catch::StartsWith("model.obj: vertex 1 joins 2 separate fans of "
                                              "faces (through faces 1 and 3)"));
  }
}

TEST_CASE("validation: NaN coordinate, bad index, repeated vertex, no faces", "[validation]") {
  FlatMesh m = unit_cube();
  m.z[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: vertex 6: coordinate is NaN or infinite"
                                        " (vertices numbered from 1)"));

  m = unit_cube();
  m.faces[7] = 8;
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: face 3 (vertices 5 9 8): vertex 9 out of "
                                        "range (8 vertices) (faces and vertices numbered from 1)"));
  m = unit_cube();
  m.faces[4] = m.faces[3];
  CHECK_THAT(error_of(m), Catch::Equals("model.obj: face 2 (vertices 1 1 2): repeated vertex"
                                        " (faces and vertices numbered from 1)"));

  CHECK_THAT(error_of(FlatMesh{}), Catch::Equals("model.obj: mesh has no faces"));
}

TEST_CASE("validation: with face lines, messages give the line of the face at fault",
          "[validation]") {
  SECTION("zero area, OBJ with comments and blank lines") {
    CHECK_THAT(file_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n# two faces\nf 1 2 3\n\n"
                             "f 1 2 4\n",
                             "m.obj"),
               Catch::Equals("m.obj:8: face 2 (vertices 1 2 4): zero area (faces and vertices "
                             "numbered from 1)"));
  }
  SECTION("non-manifold edge, OBJ: the line of the third face, and all lines") {
    CHECK_THAT(file_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\n"
                             "f 1 2 5\n",
                             "e.obj"),
               Catch::Equals("e.obj:8: edge (1, 2) is shared by 3 faces (1, 2 and 3, on lines 6, "
                             "7 and 8): non-manifold edge (faces and vertices numbered from 1)"));
  }
  SECTION("inconsistent orientation, OFF: the line of the second face") {
    CHECK_THAT(
        file_error_of("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n3 0 1 2\n3 0 1 3\n", "o.off"),
        Catch::Equals("o.off:8: edge (1, 2) is used in the same direction by faces 1 and 2, "
                      "on lines 7 and 8: inconsistent orientation (faces and vertices "
                      "numbered from 1)"));
  }
  SECTION("non-manifold vertex, ascii PLY: the line of the second fan's first face") {
    CHECK_THAT(file_error_of("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 2\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n",
                             "v.ply"),
               Catch::Equals("v.ply:16: vertex 1 joins 2 separate fans of faces (through faces 1 "
                             "and 2, on lines 15 and 16): non-manifold vertex (faces and vertices "
                             "numbered from 1)"));
  }
  SECTION("unknown lines (0, or past the vector's end) leave the line out") {
    FlatMesh m;
    m.add_vertex(0, 0, 0);
    m.add_vertex(1, 0, 0);
    m.add_vertex(2, 0, 0);
    m.add_vertex(0, 1, 0);
    m.add_face(0, 3, 1);
    m.add_face(0, 1, 2);  // zero area
    auto error_with = [&](const std::vector<int32_t>& lines) {
      try {
        validate_mesh(m, "b.ply", &lines);
      } catch (const InputError& e) { return std::string(e.what()); }
      return std::string();
    };
    CHECK_THAT(error_with({0, 0}), Catch::StartsWith("b.ply: face 2 (vertices 1 2 3): zero area"));
    CHECK_THAT(error_with({7}), Catch::StartsWith("b.ply: face 2 (vertices 1 2 3): zero area"));
    CHECK_THAT(error_with({7, 9}),
               Catch::StartsWith("b.ply:9: face 2 (vertices 1 2 3): zero area"));
    CHECK_THROWS_WITH(validate_mesh(m, "b.ply", nullptr),
                      Catch::StartsWith("b.ply: face 2 (vertices 1 2 3): zero area"));
  }
}
