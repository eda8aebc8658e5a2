// Tests of the mesh readers and writers: round trips, format variants, every
// error kind, atomic writes.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/read_mesh.h"
#include "io/readers.h"
#include "io/write_mesh.h"
#include "mesh/input_error.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace ninety;

namespace {


void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

FlatMesh obj(const std::string& text, const std::string& name = "mem.obj") {
  std::istringstream in(text);
  return read_obj(in, name);
}
FlatMesh ply(const std::string& text, const std::string& name = "mem.ply") {
  std::istringstream in(text);
  return read_ply(in, name);
}
FlatMesh off(const std::string& text, const std::string& name = "mem.off") {
  std::istringstream in(text);
  return read_off(in, name);
}

// The message of the InputError that `read` throws ("" if none).
template <class F>
std::string error_of(F&& read) {
  try {
    read();
  } catch (const InputError& e) { return e.what(); }
  return "";
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Written to `path` and read back, the mesh is the same to the last bit.
void check_round_trip(const std::string& path, const FlatMesh& mesh) {
  write_mesh(path, mesh);
  const FlatMesh back = read_mesh(path);
  CHECK(same_bits(back.x, mesh.x));
  CHECK(same_bits(back.y, mesh.y));
  CHECK(same_bits(back.z, mesh.z));
  CHECK(back.faces == mesh.faces);
}

// Coordinates chosen to break anything short of shortest-round-trip output.
FlatMesh awkward_mesh() {
  FlatMesh m;
  m.add_vertex(0.1, 1.0 / 3.0, -0.0);
  m.add_vertex(1e-300, 5e-324, std::numeric_limits<double>::max());
  m.add_vertex(3.141592653589793, -2.718281828459045e10, 123456789.000000001);
  m.add_vertex(std::nextafter(1.0, 2.0), -std::numeric_limits<double>::min(), 1e22);
  m.add_face(0, 1, 2);
  m.add_face(0, 2, 3);
  m.add_face(3, 2, 1);
  return m;
}

// Appends a scalar in the requested byte order, to build binary PLY bodies.
template <class T>
void put(std::string& out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));  // the test host is little endian
  out.append(bytes, sizeof(T));
}

// A strip of n quads (2n triangles, 2n + 2 vertices) with coordinates that
// use every digit of a double: large enough that the binary PLY reader and
// every writer cut it into many blocks handled side by side.
FlatMesh long_strip(int n) {
  FlatMesh m;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  for (int i = 0; i <= n; ++i)
    for (int row = 0; row < 2; ++row) m.add_vertex(i + jitter(random), row + jitter(random), jitter(random) / 3.0);
  for (int i = 0; i < n; ++i) {
    m.add_face(2 * i, 2 * i + 2, 2 * i + 1);
    m.add_face(2 * i + 1, 2 * i + 2, 2 * i + 3);
  }
  return m;
}

}  // namespace

TEST_CASE("io: round trip is bit exact for every format", "[io]") {
  test::TempDir dir;
  const FlatMesh mesh = awkward_mesh();
  for (const char* name : {"m.obj", "m.off", "m.ply", "UPPER.OBJ"}) {
    SECTION(name) {
      check_round_trip(dir.file(name), mesh);
    }
  }
}

TEST_CASE("io: a mesh of many blocks round-trips bit exact, in order, in every format", "[io]") {
  test::TempDir dir;
  const FlatMesh mesh = long_strip(150000);  // 300,002 vertices, 300,000 faces
  for (const char* name : {"m.obj", "m.off", "m.ply"}) {
    SECTION(name) {
      check_round_trip(dir.file(name), mesh);
    }
  }
}

TEST_CASE("io: a bad record deep in a large binary PLY is found and reported", "[io]") {
  // The fast loop decodes blocks side by side; a record it cannot take in a
  // late block must hand the whole file to the general reader, which names it.
  test::TempDir dir;
  const FlatMesh mesh = long_strip(100000);
  const std::string path = dir.file("m.ply");
  write_mesh(path, mesh);
  std::ifstream in(path, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t body = good.find("end_header\n") + std::string("end_header\n").size();
  const std::size_t nv = mesh.num_vertices();
  SECTION("a NaN coordinate") {
    std::string data = good;
    const std::size_t bad_vertex = nv - 5;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(&data[body + 24 * bad_vertex + 8], &nan, 8);
    CHECK_THAT(error_of([&] { ply(data, "n.ply"); }),
               Catch::Contains("n.ply: vertex " + std::to_string(bad_vertex) + ":") && Catch::Contains("NaN or infinite"));
  }
  SECTION("an index out of range") {
    std::string data = good;
    const std::size_t bad_face = mesh.num_faces() - 3;
    const int32_t beyond = static_cast<int32_t>(nv);
    std::memcpy(&data[body + 24 * nv + 13 * bad_face + 1 + 4], &beyond, 4);
    CHECK_THAT(error_of([&] { ply(data, "n.ply"); }),
               Catch::Contains("n.ply: face " + std::to_string(bad_face) + ":") &&
                   Catch::Contains("vertex index " + std::to_string(nv) + " out of range"));
  }
  SECTION("a good file reads as written") {
    const FlatMesh back = ply(good);
    CHECK(same_bits(back.x, mesh.x));
    CHECK(back.faces == mesh.faces);
  }
}

TEST_CASE("io: OBJ index forms, negatives, extra columns, CRLF, comments", "[io]") {
  const std::string text =
      "# a comment\r\n"
      "mtllib x.mtl\r\n"
      "o thing\r\n"
      "\r\n"
      "v 0 0 0 1.0\r\n"          // w ignored
      "v 1 0 0 0.5 0.5 0.5\r\n"  // colour ignored
      "v +1 1 0\r\n"
      "v 0 1e0 0\r\n"
      "vt 0 0\r\nvn 0 0 1\r\ng group\r\ns off\r\nusemtl red\r\n"
      "f 1/1 2/2 3/3\r\n"
      "f 1//1 3//1 4//1\r\n"
      "f 1/1/1 2/1/1 3/1/1 # trailing comment\r\n"
      "f -4 -3 -1\r\n"
      "l 1 2\r\n";
  const FlatMesh m = obj(text);
  REQUIRE(m.num_vertices() == 4);
  CHECK(m.x == std::vector<double>{0, 1, 1, 0});
  CHECK(m.y == std::vector<double>{0, 0, 1, 1});
  CHECK(m.faces == std::vector<int32_t>{0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 1, 3});
}

TEST_CASE("io: OBJ polygons are triangulated with their winding", "[io]") {
  SECTION("convex quad: two triangles over the same four corners") {
    const FlatMesh m = obj("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
    REQUIRE(m.num_faces() == 2);
    for (std::size_t f = 0; f < 2; ++f) {  // counter-clockwise, like the quad
      const int32_t* c = &m.faces[3 * f];
      const double cross = (m.x[c[1]] - m.x[c[0]]) * (m.y[c[2]] - m.y[c[0]]) -
                           (m.y[c[1]] - m.y[c[0]]) * (m.x[c[2]] - m.x[c[0]]);
      CHECK(cross > 0);
    }
  }
  SECTION("non-convex L in a tilted plane: ears, not a fan") {
    // An L-shaped hexagon whose fan from corner 0 would leave the polygon,
    // rotated out of the xy plane so the best-fit plane matters.
    const double pts[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::string text;
    for (const auto& p : pts)
      text += "v " + std::to_string(p[0]) + " " + std::to_string(p[1] * 0.6) + " " +
              std::to_string(p[1] * 0.8) + "\n";
    // Start at the reflex corner (1,1) so that a fan from the first corner
    // would produce triangles outside the polygon.
    text += "f 4 5 6 1 2 3\n";
    const FlatMesh m = obj(text);
    REQUIRE(m.num_faces() == 4);
    double area = 0;
    for (std::size_t f = 0; f < 4; ++f) {
      const int32_t* c = &m.faces[3 * f];
      // Unproject: u = x, v = y / 0.6.
      auto u = [&](int k) { return m.x[c[k]]; };
      auto v = [&](int k) { return m.y[c[k]] / 0.6; };
      const double cross = (u(1) - u(0)) * (v(2) - v(0)) - (v(1) - v(0)) * (u(2) - u(0));
      CHECK(cross > 0);  // every triangle keeps the polygon's winding
      area += cross / 2;
    }
    CHECK(area == Approx(3.0));  // the L's area: no triangle sticks out
  }
}

TEST_CASE("io: PLY ascii with extra properties and elements", "[io]") {
  const std::string text =
      "ply\r\n"
      "format ascii 1.0\r\n"
      "comment made by hand\r\n"
      "obj_info nothing\r\n"
      "element vertex 4\r\n"
      "property float32 x\r\n"
      "property float nx\r\n"
      "property double y\r\n"
      "property list uchar float extra\r\n"
      "property int z\r\n"
      "property uchar red\r\n"
      "element face 2\r\n"
      "property int flags\r\n"
      "property list uchar int vertex_indices\r\n"
      "property list uint8 float texcoord\r\n"
      "element edge 1\r\n"
      "property int vertex1\r\n"
      "property list int int others\r\n"
      "end_header\r\n"
      "0 9 0 2 1.5 2.5 0 255\r\n"
      "1 9 0 0 0 7\r\n"
      "1.5 9 1 1 0.25 2 128\r\n"
      "0 9 1 0 2 0\r\n"
      "7 4 0 1 2 3 2 0.5 0.5\r\n"
      "8 3 3 2 1 0\r\n"
      "0 3 1 2 3\r\n";
  const FlatMesh m = ply(text);
  CHECK(m.x == std::vector<double>{0, 1, 1.5, 0});
  CHECK(m.y == std::vector<double>{0, 0, 1, 1});
  CHECK(m.z == std::vector<double>{0, 0, 2, 2});
  CHECK(m.num_faces() == 3);  // a quad and a triangle
  CHECK(std::vector<int32_t>(m.faces.end() - 3, m.faces.end()) == std::vector<int32_t>{3, 2, 1});
}

TEST_CASE("io: PLY binary triangles read by the fast loop give what the general reader gives", "[io]") {
  // The same random-ish mesh twice: in the common layout (vertex scalars,
  // then faces with one index list: the fast loop) and with a face flag
  // before the list (only the general reader takes that).
  for (const bool big : {false, true})
    for (const bool doubles : {false, true})
      for (const bool quad : {false, true}) {
        auto file = [&](bool with_flags) {
          std::string data = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                             " 1.0\nelement vertex 5\n";
          for (const char* p : {"x", "nx", "y", "z"})
            data += std::string("property ") + (doubles || p[0] == 'n' ? "double " : "float ") + p + "\n";
          data += "property uchar red\nelement face 3\n";
          if (with_flags) data += "property uchar flags\n";
          data += "property list uchar uint vertex_indices\nend_header\n";
          for (int v = 0; v < 5; ++v) {
            const double c[3] = {0.1 * v + 1.0 / 3.0, v * v - 2.5, std::sqrt(2.0 + v)};
            for (int k = 0; k < 4; ++k) {
              const double value = k == 1 ? -1.0 : c[k == 0 ? 0 : k - 1];
              if (doubles || k == 1)
                put(data, value, big);
              else
                put(data, static_cast<float>(value), big);
            }
            put<uint8_t>(data, 7, big);
          }
          const std::vector<std::vector<uint32_t>> faces = {{0, 1, 2}, {2, 1, 3}, quad ? std::vector<uint32_t>{1, 4, 3, 2} : std::vector<uint32_t>{1, 4, 3}};
          for (const auto& f : faces) {
            if (with_flags) put<uint8_t>(data, 1, big);
            put<uint8_t>(data, static_cast<uint8_t>(f.size()), big);
            for (uint32_t i : f) put(data, i, big);
          }
          return data;
        };
        const FlatMesh fast = ply(file(false)), general = ply(file(true));
        CHECK(same_bits(fast.x, general.x));
        CHECK(same_bits(fast.y, general.y));
        CHECK(same_bits(fast.z, general.z));
        CHECK(fast.faces == general.faces);
        CHECK(fast.num_vertices() == 5);
        CHECK(fast.num_faces() == (quad ? 4u : 3u));
        CHECK(fast.x[1] == (doubles ? 0.1 + 1.0 / 3.0 : static_cast<double>(static_cast<float>(0.1 + 1.0 / 3.0))));
      }
}

TEST_CASE("io: PLY binary little and big endian, mixed scalar types", "[io]") {
  for (const bool big : {false, true}) {
    SECTION(big ? "big endian" : "little endian") {
      std::string data = "ply\nformat ";
      data += big ? "binary_big_endian" : "binary_little_endian";
      data +=
          " 1.0\n"
          "element vertex 3\n"
          "property float x\nproperty uchar red\nproperty double y\n"
          "property short z\nproperty list uchar ushort junk\n"
          "element material 1\nproperty list int uint16 stuff\nproperty int8 k\n"
          "element face 1\n"
          "property uchar flags\nproperty list uint8 uint32 vertex_index\n"
          "end_header\n";
      const float xs[3] = {0.5f, 1.25f, -3.0f};
      const double ys[3] = {0.1, 0.2, 1.0 / 3.0};
      const int16_t zs[3] = {-7, 0, 300};
      for (int v = 0; v < 3; ++v) {
        put(data, xs[v], big);
        put<uint8_t>(data, 200, big);
        put(data, ys[v], big);
        put(data, zs[v], big);
        put<uint8_t>(data, 2, big);
        put<uint16_t>(data, 1, big);
        put<uint16_t>(data, 2, big);
      }
      put<int32_t>(data, 2, big);  // the material element: skipped
      put<uint16_t>(data, 5, big);
      put<uint16_t>(data, 6, big);
      put<int8_t>(data, -1, big);
      put<uint8_t>(data, 0, big);  // flags
      put<uint8_t>(data, 3, big);
      put<uint32_t>(data, 2, big);
      put<uint32_t>(data, 0, big);
      put<uint32_t>(data, 1, big);
      const FlatMesh m = ply(data);
      CHECK(m.x == std::vector<double>{0.5, 1.25, -3.0});
      CHECK(same_bits(m.y, std::vector<double>{0.1, 0.2, 1.0 / 3.0}));
      CHECK(m.z == std::vector<double>{-7, 0, 300});
      CHECK(m.faces == std::vector<int32_t>{2, 0, 1});
    }
  }
}

TEST_CASE("io: OFF with comments, polygons and colour columns", "[io]") {
  const FlatMesh m =
      off("COFF # colours follow each vertex\n"
          "# a comment line\n"
          "\n"
          "4 2 0\n"
          "0 0 0 255 0 0 255\n"
          "1 0 0 255 0 0 255\n"
          "1 1 0 255 0 0 255\n"
          "0 1 0 255 0 0 255\n"
          "# faces\n"
          "4 0 1 2 3 0.5 0.5 0.5\n"
          "3 0 2 1\n");
  CHECK(m.num_vertices() == 4);
  CHECK(m.num_faces() == 3);
  const FlatMesh counts_on_header = off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(counts_on_header.faces == std::vector<int32_t>{0, 1, 2});
}

TEST_CASE("io: reads the bundled femur", "[io]") {
  const FlatMesh m = read_mesh(std::string(NINETY_SOURCE_DIR) + "/data/fd_femur.obj");
  CHECK(m.num_vertices() == 3940);
  CHECK(m.num_faces() == 7876);
}

TEST_CASE("io: error: file missing", "[io]") {
  test::TempDir dir;
  const std::string path = dir.file("absent.obj");
  const std::string e = error_of([&] { read_mesh(path); });
  CHECK_THAT(e, Catch::Contains(path) && Catch::Contains("cannot open"));
}

TEST_CASE("io: error: file unreadable (a directory)", "[io]") {
  test::TempDir dir;
  fs::create_directory(dir.file("folder.obj"));
  const std::string e = error_of([&] { read_mesh(dir.file("folder.obj")); });
  CHECK_THAT(e, Catch::Contains("folder.obj") && Catch::Contains("directory"));
}

TEST_CASE("io: error: unknown extension", "[io]") {
  CHECK_THAT(error_of([] { read_mesh("mesh.3mf"); }),
             Catch::Contains("mesh.3mf") && Catch::Contains("unknown mesh file extension '.3mf'"));
  CHECK_THAT(error_of([] { read_mesh("noextension"); }), Catch::Contains("no extension"));
  CHECK_THAT(error_of([] { write_mesh("out.3mf", awkward_mesh()); }),
             Catch::Contains("out.3mf") && Catch::Contains("unknown mesh file extension"));
}

TEST_CASE("io: error: malformed number or line", "[io]") {
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 1 abc 0\nf 1 2 3\n", "bad.obj"); }),
             Catch::Contains("bad.obj:3:") && Catch::Contains("malformed number 'abc'"));
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3x\n", "bad.obj"); }),
             Catch::Contains("bad.obj:4:") && Catch::Contains("malformed face index '3x'"));
  CHECK_THAT(error_of([] { obj("v 0 0\n", "bad.obj"); }),
             Catch::Contains("bad.obj:1:") &&
                 Catch::Contains("vertex needs 3 coordinates (x y z), found 2"));
  CHECK_THAT(error_of([] { obj("v 0 0 0\n1 2 3\n", "bad.obj"); }),
             Catch::Contains("bad.obj:2:") && Catch::Contains("malformed line"));
  CHECK_THAT(error_of([] { off("OFF\n3 1 0\n0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n", "bad.off"); }),
             Catch::Contains("bad.off:4:") && Catch::Contains("malformed number 'zero'"));
  CHECK_THAT(error_of([] { off("OFF\nthree 1 0\n", "bad.off"); }),
             Catch::Contains("bad.off:2:") && Catch::Contains("malformed vertices count"));
  CHECK_THAT(error_of([] {
               ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 q\n3 0 1 2\n",
                   "bad.ply");
             }),
             Catch::Contains("bad.ply:12: vertex 2:") && Catch::Contains("malformed number 'q'"));
  CHECK_THAT(error_of([] {
               ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\n", "bad.ply");
             }),
             Catch::Contains("bad.ply:4:") && Catch::Contains("unknown property type 'float128'"));
  CHECK_THAT(error_of([] { ply("solid stl\n", "bad.ply"); }),
             Catch::Contains("bad.ply:1:") && Catch::Contains("not a PLY file"));
}

TEST_CASE("io: error: index out of range", "[io]") {
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "r.obj"); }),
             Catch::Contains("r.obj:4:") && Catch::Contains("vertex index 9 out of range") &&
                 Catch::Contains("3 vertices"));
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "r.obj"); }),
             Catch::Contains("r.obj:4:") && Catch::Contains("vertex index -4 out of range"));
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "r.obj"); }),
             Catch::Contains("r.obj:4:") && Catch::Contains("index 0 is invalid"));
  CHECK_THAT(
      error_of([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "r.off"); }),
      Catch::Contains("r.off:6:") && Catch::Contains("vertex index 3 out of range (3 vertices)"));
  std::string data =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  for (int i = 0; i < 9; ++i) put<float>(data, static_cast<float>(i), false);
  put<uint8_t>(data, 3, false);
  for (int32_t i : {0, 1, 2}) put(data, i, false);
  put<uint8_t>(data, 3, false);
  for (int32_t i : {0, 1, 7}) put(data, i, false);
  CHECK_THAT(error_of([&] { ply(data, "r.ply"); }),
             Catch::Contains("r.ply: face 1:") &&
                 Catch::Contains("vertex index 7 out of range (3 vertices)"));
}

TEST_CASE("io: error: NaN or infinite coordinate", "[io]") {
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv nan 0 0\n", "n.obj"); }),
             Catch::Contains("n.obj:2:") && Catch::Contains("NaN or infinite"));
  CHECK_THAT(error_of([] { off("OFF\n3 1 0\n0 0 0\n1 inf 0\n", "n.off"); }),
             Catch::Contains("n.off:4:") && Catch::Contains("NaN or infinite"));
  std::string data =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n";
  for (double d : {0.0, 0.0, 0.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 0.0})
    put(data, d, true);
  CHECK_THAT(error_of([&] { ply(data, "n.ply"); }),
             Catch::Contains("n.ply: vertex 1:") && Catch::Contains("NaN or infinite"));
}

TEST_CASE("io: error: truncated file", "[io]") {
  CHECK_THAT(error_of([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n", "t.off"); }),
             Catch::Contains("t.off:5:") &&
                 Catch::Contains("file ends after 2 of 3 vertices declared by the counts line "
                                 "(line 2)"));
  CHECK_THAT(error_of([] { off("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off"); }),
             Catch::Contains("t.off:7:") &&
                 Catch::Contains("file ends after 1 of 2 faces declared by the counts line "
                                 "(line 2)"));
  CHECK_THAT(error_of([] {
               ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                   "t.ply");
             }),
             Catch::Contains("t.ply:") && Catch::Contains("face 1:") &&
                 Catch::Contains("file ends early") && Catch::Contains("declares 2 face"));
  std::string data =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  for (int i = 0; i < 9; ++i) put<float>(data, static_cast<float>(i), false);
  put<uint8_t>(data, 3, false);
  put<int32_t>(data, 0, false);
  put<int32_t>(data, 1, false);  // the third index is missing
  CHECK_THAT(error_of([&] { ply(data, "t.ply"); }),
             Catch::Contains("t.ply: face 0:") && Catch::Contains("file ends early"));
  CHECK_THAT(error_of([] { ply("ply\nformat ascii 1.0\nelement vertex 3\n", "t.ply"); }),
             Catch::Contains("t.ply:4:") && Catch::Contains("file ends inside the PLY header"));
}

// The octahedron as OFF text under a given counts line: vertices on lines
// 3-8, faces on lines 9-16.
std::string octahedron_off(const std::string& counts) {
  return "OFF\n" + counts +
         "\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
         "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
}

TEST_CASE("io: error: OFF counts line disagrees with the file", "[io]") {
  CHECK(off(octahedron_off("6 8 0")).num_faces() == 8);
  SECTION("fewer faces declared than the file holds") {
    CHECK_THAT(error_of([] { off(octahedron_off("6 7 0"), "c.off"); }),
               Catch::Equals("c.off:16: unexpected data after the last face ('3 0 3 5'): the "
                             "counts line (line 2) declared 7 faces"));
    CHECK_THAT(error_of([] { off(octahedron_off("6 1 0") + "# trailing comment\n", "c.off"); }),
               Catch::StartsWith("c.off:10: unexpected data after the last face ('3 2 1 4')") &&
                   Catch::EndsWith("declared 1 faces"));
    // Counts on the header line: that is the counts line.
    CHECK_THAT(error_of([] { off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n", "c.off"); }),
               Catch::StartsWith("c.off:6: unexpected data after the last face") &&
                   Catch::Contains("the counts line (line 1) declared 1 faces"));
    // Trailing blank lines and comments are not data.
    CHECK(off(octahedron_off("6 8 0") + "\n  \n# end\n").num_faces() == 8);
  }
  SECTION("more faces declared than the file holds") {
    CHECK_THAT(error_of([] { off(octahedron_off("6 9 0"), "c.off"); }),
               Catch::Equals("c.off:17: file ends after 8 of 9 faces declared by the counts line "
                             "(line 2)"));
  }
  SECTION("more vertices declared than the file holds") {
    // The first face line is read as vertex 7, so the faces then run out...
    CHECK_THAT(error_of([] { off(octahedron_off("7 8 0"), "c.off"); }),
               Catch::Equals("c.off:9: expected vertex 7 of 7 declared by the counts line (line "
                             "2), found a face line ('3 0 2 4')"));
    // ... or the vertices do ...
    CHECK_THAT(error_of([] { off(octahedron_off("20 8 0"), "c.off"); }),
               Catch::Equals("c.off:9: expected vertex 7 of 20 declared by the counts line (line "
                             "2), found a face line ('3 0 2 4')"));
    // ... or, when the face count is short too, the file would parse with an
    // unused vertex: refused all the same.
    CHECK_THAT(error_of([] { off(octahedron_off("7 7 0"), "c.off"); }),
               Catch::Equals("c.off:9: expected vertex 7 of 7 declared by the counts line (line "
                             "2), found a face line ('3 0 2 4')"));
  }
  SECTION("fewer vertices declared than the file holds") {
    CHECK_THAT(error_of([] { off(octahedron_off("5 8 0"), "c.off"); }),
               Catch::Equals("c.off:8: expected face 1 of 8 declared by the counts line (line 2), "
                             "found a vertex line ('0 0 -1'); the counts line declared only 5 "
                             "vertices"));
    CHECK_THAT(error_of([] { off(octahedron_off("4 8 0"), "c.off"); }),
               Catch::StartsWith("c.off:7: expected face 1 of 8") &&
                   Catch::EndsWith("declared only 4 vertices"));
  }
  SECTION("a bad face line later on is not blamed on the counts") {
    CHECK_THAT(error_of([] { off("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 0 1\n", "c.off"); }),
               Catch::Equals("c.off:7: face has 0 vertices (at least 3 needed)"));
  }
  SECTION("COFF vertices that read as faces are only blamed when unused") {
    // Vertex 4 ("3 0 1 2 3 1 1": x y z r g b a) reads as a face but is used,
    // so the bad face line is reported as it is.
    CHECK_THAT(error_of([] {
                 off("COFF\n4 2 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n1 1 0 1 1 1 1\n3 0 1 2 3 1 1\n"
                     "3 0 1 3\n3 0 2 x\n",
                     "c.off");
               }),
               Catch::Equals("c.off:8: malformed face index 'x'"));
  }
  SECTION("COFF vertices with integer colours are still read") {
    CHECK(off("COFF\n4 2 0\n0 0 0 3 0 1 2\n1 0 0 3 1 2 3\n1 1 0 3 0 2 3\n0 1 0 3 0 1 3\n"
              "3 0 1 2\n3 0 2 3\n")
              .num_faces() == 2);
  }
}

TEST_CASE("io: number too large or too small for a double", "[io]") {
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 1e999\nv 0 1 0\nf 1 2 3\n", "b.obj"); }),
             Catch::Equals("b.obj:2: coordinate out of range of a double (infinite): '1e999' in "
                           "vertex"));
  CHECK_THAT(error_of([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 -1E+400 0\n3 0 1 2\n", "b.off"); }),
             Catch::Equals("b.off:5: coordinate out of range of a double (infinite): '-1E+400' in "
                           "vertex"));
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  CHECK_THAT(error_of([&] { ply(ply_head + "0 0 0\n1 0 0\n0 1 +1e999\n3 0 1 2\n", "b.ply"); }),
             Catch::Equals("b.ply:12: vertex 2: coordinate out of range of a double (infinite): "
                           "'+1e999'"));
  CHECK_THAT(
      error_of([&] { ply(ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 1e999\n", "b.ply"); }),
      Catch::Equals("b.ply:13: face 0: number out of range of a double (infinite): '1e999'"));
  // Too small is not an error: the nearest double is zero, of the number's sign.
  const FlatMesh tiny =
      obj("v 1e-999 -1e-999 0.000000001e-400\nv -123456789e-1000000000000000000000 0 0\n"
          "v 1 0 0\nv 0 1 0\nf 1 3 4\n");
  CHECK(tiny.x[0] == 0.0);
  CHECK_FALSE(std::signbit(tiny.x[0]));
  CHECK(tiny.y[0] == 0.0);
  CHECK(std::signbit(tiny.y[0]));
  CHECK(tiny.z[0] == 0.0);
  CHECK(tiny.x[1] == 0.0);
  CHECK(std::signbit(tiny.x[1]));
  // Long in digits but not out of range, and subnormals, are plain numbers.
  const FlatMesh fine =
      obj("v 1e308 5e-324 100000000000000000000000000000e-30\nv 0.000000000000000000001e329 0 0\n"
          "v 1 0 0\nv 0 1 0\nf 1 3 4\n");
  CHECK(fine.x[0] == 1e308);
  CHECK(fine.y[0] == 5e-324);
  CHECK(fine.z[0] == 0.1);
  CHECK(fine.x[1] == 1e308);
}

TEST_CASE("io: face lines", "[io]") {
  std::vector<int32_t> lines = {99, 99};  // replaced, not appended to
  SECTION("OBJ: a split polygon gives each triangle its line") {
    std::istringstream in("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n# faces\nf 1 2 3 4\n\nf 1 3 2\n");
    const FlatMesh m = read_obj(in, "l.obj", &lines);
    CHECK(m.num_faces() == 3);
    CHECK(lines == std::vector<int32_t>{6, 6, 8});
  }
  SECTION("OFF") {
    std::istringstream in(octahedron_off("6 8 0"));
    read_off(in, "l.off", &lines);
    CHECK(lines == std::vector<int32_t>{9, 10, 11, 12, 13, 14, 15, 16});
  }
  SECTION("ascii PLY, faces before vertices, several lines per element") {
    std::istringstream in(
        "ply\nformat ascii 1.0\nelement face 2\nproperty list uchar int vertex_indices\n"
        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
        "4 0 1 2 3\n\n3\n0 2 1\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n");
    const FlatMesh m = read_ply(in, "l.ply", &lines);
    // The triangle is taken at once, the quad split once there are vertices.
    REQUIRE(m.num_faces() == 3);
    CHECK(std::vector<int32_t>(m.faces.begin(), m.faces.begin() + 3) ==
          std::vector<int32_t>{0, 2, 1});
    CHECK(lines == std::vector<int32_t>{12, 10, 10});
  }
  SECTION("binary PLY: unknown") {
    std::string data =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    for (float c : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) put(data, c, false);
    put<uint8_t>(data, 3, false);
    for (int32_t i : {0, 1, 2}) put(data, i, false);
    std::istringstream in(data);
    read_ply(in, "l.ply", &lines);
    CHECK(lines == std::vector<int32_t>{0});
  }
  SECTION("read_mesh from a file") {
    test::TempDir dir;
    const std::string path = dir.file("l.obj");
    write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK(read_mesh(path, &lines).num_faces() == 1);
    CHECK(lines == std::vector<int32_t>{4});
    CHECK(read_mesh(path, nullptr).num_faces() == 1);
  }
}

TEST_CASE("io: error: face with fewer than 3 vertices", "[io]") {
  CHECK_THAT(error_of([] { obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "s.obj"); }),
             Catch::Contains("s.obj:3:") && Catch::Contains("face has 2 vertices"));
  CHECK_THAT(error_of([] { off("OFF\n2 1 0\n0 0 0\n1 0 0\n2 0 1\n", "s.off"); }),
             Catch::Contains("s.off:5:") && Catch::Contains("face has 2 vertices"));
  CHECK_THAT(error_of([] {
               ply("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n2 0 1\n",
                   "s.ply");
             }),
             Catch::Contains("s.ply:12: face 0:") && Catch::Contains("face has 2 vertices"));
}

TEST_CASE("io: a triangle with a repeated vertex is passed through as it is, by every reader", "[io]") {
  // Validation reports such faces (and a repair step drops and counts them);
  // the readers keep them.
  CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -3\n").faces == std::vector<int32_t>{0, 1, 0});
  CHECK(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 0\n").faces == std::vector<int32_t>{0, 1, 0});
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  CHECK(ply(header + "0 0 0\n1 0 0\n0 1 0\n3 2 2 1\n").faces == std::vector<int32_t>{2, 2, 1});
  // Binary PLY, both the fast triangle loop and the general reader (a
  // triangle after the vertices, a face before them).
  FlatMesh m;
  m.add_vertex(0, 0, 0), m.add_vertex(1, 0, 0), m.add_vertex(0, 1, 0);
  m.add_face(0, 1, 2), m.add_face(1, 1, 2);
  test::TempDir dir;
  write_mesh(dir.file("r.ply"), m);
  CHECK(read_mesh(dir.file("r.ply")).faces == m.faces);
}

TEST_CASE("io: a polygon loses its consecutive repeated corners before it is triangulated", "[io]") {
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  // a b b c d (and the wrap-around d ... d) is the quad a b c d.
  CHECK(obj(square + "f 1 2 2 3 4\n").num_faces() == 2);
  CHECK(obj(square + "f 4 1 2 3 4\n").num_faces() == 2);
  CHECK(obj(square + "f 1 2 2 3 4\n").faces == obj(square + "f 1 2 3 4\n").faces);
  // Three distinct corners left: one proper triangle.
  CHECK(obj(square + "f 1 1 2 3\n").faces == std::vector<int32_t>{0, 1, 2});
  // Fewer than 3 distinct corners left: one triangle holding the repeated
  // vertex (a b b), for validation to see.
  CHECK(obj(square + "f 1 2 2 2\n").faces == std::vector<int32_t>{0, 1, 1});
  CHECK(obj(square + "f 1 2 1 2\n").faces == std::vector<int32_t>{0, 1, 1});
  CHECK(obj(square + "f 3 3 3 3\n").faces == std::vector<int32_t>{2, 2, 2});
  CHECK(off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 1 0\n").faces == std::vector<int32_t>{0, 1, 1});
  CHECK(ply("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 1 2 2 3\n")
            .num_faces() == 2);
}

TEST_CASE("io: error: empty mesh", "[io]") {
  CHECK_THAT(error_of([] { obj("# nothing\nv 0 0 0\n", "e.obj"); }),
             Catch::Contains("e.obj") && Catch::Contains("no faces"));
  CHECK_THAT(error_of([] { off("OFF\n0 0 0\n", "e.off"); }),
             Catch::Contains("e.off") && Catch::Contains("no faces"));
  CHECK_THAT(error_of([] { off("", "e.off"); }),
             Catch::Contains("e.off") && Catch::Contains("no faces"));
  CHECK_THAT(error_of([] {
               ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n0 0 0\n",
                   "e.ply");
             }),
             Catch::Contains("e.ply") && Catch::Contains("no faces"));
}

TEST_CASE("io: write is atomic and leaves no temporary", "[io]") {
  test::TempDir dir;
  const std::string path = dir.file("out.ply");
  write_text(path, "old contents");
  write_mesh(path, awkward_mesh());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.path))
    names.push_back(entry.path().filename().string());
  CHECK(names == std::vector<std::string>{"out.ply"});
  CHECK(read_mesh(path).num_faces() == 3);  // replaced, not appended to
}

TEST_CASE("io: write into a missing directory throws and leaves nothing", "[io]") {
  test::TempDir dir;
  const std::string path = dir.file("missing/sub/out.obj");
  CHECK_THAT(error_of([&] { write_mesh(path, awkward_mesh()); }),
             Catch::Contains(path) && Catch::Contains("cannot write"));
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("io: output path must differ from the input", "[io]") {
  test::TempDir dir;
  const std::string input = dir.file("in.obj");
  write_mesh(input, awkward_mesh());
  const std::string other_spelling = (dir.path / "." / "in.obj").string();
  CHECK_THAT(error_of([&] { check_output_differs_from_input(input, other_spelling); }),
             Catch::Contains("same file as the input"));
  fs::create_hard_link(input, dir.file("link.obj"));
  CHECK_THAT(error_of([&] { check_output_differs_from_input(input, dir.file("link.obj")); }),
             Catch::Contains("same file"));
  CHECK_NOTHROW(check_output_differs_from_input(input, dir.file("new.obj")));
  write_mesh(dir.file("other.obj"), awkward_mesh());
  CHECK_NOTHROW(check_output_differs_from_input(input, dir.file("other.obj")));
}

TEST_CASE("io: an OFF line starting with the largest int64 is no overflow (fuzz regression)", "[io]") {
  // Found by the fuzz smoke run under UBSan: telling a vertex line from a
  // face line computed n + 1 for a first number n of 9223372036854775807.
  // The fuzzer's input, byte for byte.
  static const char kInput[] = " \x0a" " 0 040 M000\x00" "\x00" "\x00" "\x0a" "000000000000000000000000009223372036854775807 1 0\x0a" "0 0 1\x0a" "3 0 `\x00" "\x00" "";
  const std::string off(kInput, sizeof kInput - 1);
  try {
    read_mesh_buffer(off.data(), off.size(), "overflow.off");
  } catch (const InputError&) {
  }
  SUCCEED("read without undefined behaviour (the sanitizer jobs run this)");
}
