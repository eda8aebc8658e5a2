// Tests of the STL reader and writer (binary and ascii, corners welded by
// exact position) and of the binary OFF reader.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/remesher.h"
#include "io/read_mesh.h"
#include "io/readers.h"
#include "io/write_mesh.h"
#include "mesh/input_error.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace ninety;

namespace {


std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

FlatMesh stl(const std::string& bytes, const std::string& name = "mem.stl",
             std::vector<int32_t>* lines = nullptr) {
  return read_stl_buffer(bytes.data(), bytes.size(), name, lines);
}
FlatMesh off(const std::string& bytes, const std::string& name = "mem.off") {
  return read_off_buffer(bytes.data(), bytes.size(), name);
}

template <class F>
std::string error_of(F&& read) {
  try {
    read();
  } catch (const InputError& e) { return e.what(); }
  return "";
}

// Byte builders, independent of the host's byte order.
void put_u32_le(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void put_u32_be(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
uint32_t float_bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
void put_f32_le(std::string& s, float f) { put_u32_le(s, float_bits(f)); }
void put_f32_be(std::string& s, float f) { put_u32_be(s, float_bits(f)); }
void put_i32_be(std::string& s, int32_t v) { put_u32_be(s, static_cast<uint32_t>(v)); }

// A binary STL of the mesh's faces, written here (not by write_mesh), with
// the given 80-byte header text and `declared` facets in the count field.
std::string binary_stl(const FlatMesh& m, const std::string& header, int64_t declared = -1) {
  std::string s = header.substr(0, 80);
  s.resize(80, ' ');
  put_u32_le(s, static_cast<uint32_t>(declared < 0 ? static_cast<int64_t>(m.num_faces()) : declared));
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) put_f32_le(s, 0.0f);  // normal: ignored
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(m.faces[3 * f + k]);
      put_f32_le(s, static_cast<float>(m.x[v]));
      put_f32_le(s, static_cast<float>(m.y[v]));
      put_f32_le(s, static_cast<float>(m.z[v]));
    }
    s += std::string(2, '\0');
  }
  return s;
}

std::string ascii_stl(const FlatMesh& m, const std::string& name = "part") {
  std::ostringstream out;
  out.precision(17);
  out << "solid " << name << "\n";
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(m.faces[3 * f + k]);
      out << "      vertex " << m.x[v] << " " << m.y[v] << " " << m.z[v] << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

double to_float(double v) { return static_cast<double>(static_cast<float>(v)); }

// Empty when `back` is `mesh` up to a relabelling of the vertices, with
// `mesh`'s coordinates rounded to float (`rounded`) or kept: the same faces
// in the same order, corner for corner, one vertex of `back` per vertex of
// `mesh` used by a face. Otherwise says where they first differ.
std::string connectivity_difference(const FlatMesh& mesh, const FlatMesh& back, bool rounded) {
  if (back.num_faces() != mesh.num_faces())
    return std::to_string(back.num_faces()) + " faces, expected " + std::to_string(mesh.num_faces());
  auto coordinate = [&](double v) { return rounded ? to_float(v) : v; };
  std::vector<int32_t> to_back(mesh.num_vertices(), -1), to_mesh(back.num_vertices(), -1);
  for (std::size_t c = 0; c < mesh.faces.size(); ++c) {
    const int32_t a = mesh.faces[c], b = back.faces[c];
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (back.x[ub] != coordinate(mesh.x[ua]) || back.y[ub] != coordinate(mesh.y[ua]) ||
        back.z[ub] != coordinate(mesh.z[ua]))
      return "corner " + std::to_string(c) + ": vertex " + std::to_string(b) + " is not at vertex " +
             std::to_string(a) + "'s position";
    if ((to_back[ua] >= 0 && to_back[ua] != b) || (to_mesh[ub] >= 0 && to_mesh[ub] != a))
      return "corner " + std::to_string(c) + ": vertices " + std::to_string(a) + " and " +
             std::to_string(b) + " are not one to one";
    to_back[ua] = b, to_mesh[ub] = a;
  }
  for (std::size_t v = 0; v < back.num_vertices(); ++v)
    if (to_mesh[v] < 0) return "vertex " + std::to_string(v) + " of the result is in no face";
  return "";
}

// A small closed mesh with coordinates that floats cannot hold exactly.
FlatMesh awkward_cube() {
  FlatMesh m = test::unit_cube();
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    m.x[v] = m.x[v] * 0.1 + 1.0 / 3.0;
    m.y[v] = m.y[v] * std::sqrt(2.0) - 7.25;
    m.z[v] = -m.z[v] * 1e-3;
  }
  return m;
}

// A binary OFF ("OFF BINARY", big endian) of the mesh.
std::string binary_off(const FlatMesh& m, const std::string& keyword = "OFF") {
  std::string s = keyword + " BINARY\n";
  put_i32_be(s, static_cast<int32_t>(m.num_vertices()));
  put_i32_be(s, static_cast<int32_t>(m.num_faces()));
  put_i32_be(s, 0);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    put_f32_be(s, static_cast<float>(m.x[v]));
    put_f32_be(s, static_cast<float>(m.y[v]));
    put_f32_be(s, static_cast<float>(m.z[v]));
  }
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    put_i32_be(s, 3);
    for (int k = 0; k < 3; ++k) put_i32_be(s, m.faces[3 * f + k]);
    put_i32_be(s, 0);
  }
  return s;
}

FlatMesh tetrahedron() {
  FlatMesh m;
  m.add_vertex(0, 0, 0), m.add_vertex(1, 0, 0), m.add_vertex(0, 1, 0), m.add_vertex(0, 0, 1);
  m.add_face(0, 2, 1), m.add_face(0, 1, 3), m.add_face(0, 3, 2), m.add_face(1, 2, 3);
  return m;
}

}  // namespace

// ---------------------------------------------------------------- STL ----

TEST_CASE("stl: a binary file written by write_mesh reads back welded, coordinates rounded to float", "[io][stl]") {
  test::TempDir dir;
  const FlatMesh m = awkward_cube();
  const std::string path = dir.file("cube.stl");
  write_mesh(path, m);
  CHECK(fs::file_size(path) == 84 + 50 * m.num_faces());
  const FlatMesh back = read_mesh(path);
  CHECK(back.num_vertices() == 8);
  CHECK(connectivity_difference(m, back, true) == "");
  // The cube's faces visit its vertices in an order of their own; the weld
  // numbers them by first appearance: 0 2 3, then 1, ...
  CHECK(back.faces[0] == 0);
  CHECK(back.faces[1] == 1);
  CHECK(back.faces[2] == 2);
  CHECK(back.faces[5] == 3);
}

TEST_CASE("stl: the writer's header says ninety wrote it (not 'solid'), its normals are the faces' own", "[io][stl]") {
  test::TempDir dir;
  const std::string path = dir.file("t.STL");  // the extension in any case
  write_mesh(path, tetrahedron());
  const std::string bytes = read_bytes(path);
  REQUIRE(bytes.size() == 84 + 4 * 50);
  CHECK(bytes.compare(0, 5, "solid") != 0);
  CHECK(bytes.find("ninety") < 80);
  CHECK(bytes.find("float32") < 80);
  // Face 0 (0 2 1) lies in z = 0, facing -z; face 3 (1 2 3) faces (1 1 1).
  auto float_at = [&](std::size_t offset) {
    uint32_t b = 0;
    for (int i = 3; i >= 0; --i) b = b << 8 | static_cast<unsigned char>(bytes[offset + i]);
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  };
  CHECK(float_at(84) == 0.0f);
  CHECK(float_at(88) == 0.0f);
  CHECK(float_at(92) == -1.0f);
  const float third = static_cast<float>(1 / std::sqrt(3.0));
  for (int k = 0; k < 3; ++k) CHECK(float_at(84 + 3 * 50 + 4 * k) == third);
  CHECK(bytes[84 + 48] == 0);  // attribute bytes
  CHECK(bytes[84 + 49] == 0);
}

TEST_CASE("stl: a binary file whose header starts with 'solid' is read as binary", "[io][stl]") {
  const FlatMesh m = tetrahedron();
  for (const std::string header : {"solid part exported by a CAD program", "SOLID", "  solid x\nfacet normal"}) {
    const FlatMesh back = stl(binary_stl(m, header));
    CHECK(back.num_vertices() == 4);
    CHECK(connectivity_difference(m, back, true) == "");
  }
  // Truncated, it is still taken for binary (its bytes are not text) and
  // the error says so.
  std::string cut = binary_stl(m, "solid part");
  cut.resize(cut.size() - 30);
  CHECK_THAT(error_of([&] { stl(cut, "cut.stl"); }),
             Catch::Contains("cut.stl: facet 3: file ends early") && Catch::Contains("declares 4 facets"));
}

TEST_CASE("stl: binary coordinates are little-endian float32 on any host, widened exactly", "[io][stl]") {
  std::string s(80, '\0');
  put_u32_le(s, 1);
  for (int k = 0; k < 3; ++k) put_f32_le(s, 0.0f);
  // 1.5f is 00 00 c0 3f little endian; 0.1f is not 0.1 but its float.
  const float corners[9] = {1.5f, 0.1f, -2.0f, 3.0f, 0.0f, 0.0f, 0.0f, 4.0f, 1e-30f};
  for (const float c : corners) put_f32_le(s, c);
  s += std::string(2, '\0');
  CHECK(static_cast<unsigned char>(s[84 + 12 + 2]) == 0xC0);
  CHECK(static_cast<unsigned char>(s[84 + 12 + 3]) == 0x3F);
  const FlatMesh m = stl(s);
  REQUIRE(m.num_vertices() == 3);
  CHECK(m.x[0] == 1.5);
  CHECK(m.y[0] == static_cast<double>(0.1f));
  CHECK(m.z[0] == -2.0);
  CHECK(m.z[2] == static_cast<double>(1e-30f));
  CHECK(m.faces == std::vector<int32_t>{0, 1, 2});
}

TEST_CASE("stl: an ascii cube welds to 8 vertices and 12 faces", "[io][stl]") {
  const FlatMesh cube = test::unit_cube();
  std::vector<int32_t> lines;
  const FlatMesh back = stl(ascii_stl(cube), "cube.stl", &lines);
  CHECK(back.num_vertices() == 8);
  CHECK(back.num_faces() == 12);
  CHECK(connectivity_difference(cube, back, false) == "");
  // Each triangle's line is its "facet" line: 7 lines a facet after "solid".
  REQUIRE(lines.size() == 12);
  CHECK(lines[0] == 2);
  CHECK(lines[11] == 2 + 7 * 11);
}

TEST_CASE("stl: ascii is read whatever the case and the whitespace, and several solids make one mesh", "[io][stl]") {
  const std::string text =
      "\xEF\xBB\xBFSOLID first part\r\n"
      "FACET NORMAL nan nan nan\r\n\tOUTER LOOP\r\n"
      "\tVERTEX 0 0 0\r\n\tVERTEX 1 0 0\r\n\tVERTEX 0 1 0\r\n\tENDLOOP\r\nENDFACET\r\n"
      "ENDSOLID first part\r\n"
      "solid\n facet normal 0 0 1 outer loop vertex 1 0 0 vertex 1 1 0 vertex 0 1 0 endloop endfacet\n"
      "endsolid\n";
  const FlatMesh m = stl(text);
  CHECK(m.num_vertices() == 4);
  CHECK(m.faces == std::vector<int32_t>{0, 1, 2, 1, 3, 2});
}

TEST_CASE("stl: corners weld only at exactly the same position (0 and -0 are one)", "[io][stl]") {
  const float next = std::nextafter(1.0f, 2.0f);
  std::ostringstream text;
  text.precision(9);
  text << "solid\n"
       << "facet normal 0 0 0 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\n"
       << "facet normal 0 0 0 outer loop vertex -0 0 -0 vertex " << next
       << " 0 0 vertex 0 -1 0 endloop endfacet\n"
       << "endsolid\n";
  const FlatMesh m = stl(text.str());
  CHECK(m.num_vertices() == 5);
  CHECK(m.faces == std::vector<int32_t>{0, 1, 2, 0, 3, 4});
  CHECK(!std::signbit(m.x[0]));  // the first spelling met
}

TEST_CASE("stl: a facet with a repeated corner is passed through, for validation to count", "[io][stl]") {
  const std::string text =
      "solid\nfacet normal 0 0 0 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 0 0 endloop endfacet\n"
      "endsolid\n";
  CHECK(stl(text).faces == std::vector<int32_t>{0, 1, 1});
}

TEST_CASE("stl: ascii errors name the file and the line", "[io][stl]") {
  const std::string facet = "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  CHECK_THAT(error_of([&] { stl("solid a\n" + facet + "endsolid a\n" + "garbage\n", "a.stl"); }),
             Catch::Contains("a.stl:10:") && Catch::Contains("expected 'solid'") && Catch::Contains("'garbage'"));
  CHECK_THAT(error_of([&] { stl("solid a\nfacet normal 0 0 0\nouter loop\nvertex 0 0 x\n", "b.stl"); }),
             Catch::Contains("b.stl:4:") && Catch::Contains("3 coordinates") && Catch::Contains("'x'"));
  CHECK_THAT(error_of([&] { stl("solid a\nfacet normal 0 0 0\nouter loop\nvertex 0 nan 0\n", "c.stl"); }),
             Catch::Contains("c.stl:4:") && Catch::Contains("NaN or infinite"));
  CHECK_THAT(error_of([&] { stl("solid a\nfacet normal 0 0 0\nouter loop\nvertex 0 1e999 0\n", "d.stl"); }),
             Catch::Contains("d.stl:4:") && Catch::Contains("out of range"));
  CHECK_THAT(error_of([&] { stl("solid a\n" + facet.substr(0, 50), "e.stl"); }),
             Catch::Contains("e.stl:5:") && Catch::Contains("the end of the file"));
  CHECK_THAT(error_of([&] { stl("solid a\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", "f.stl"); }),
             Catch::Contains("f.stl:6:") && Catch::Contains("facet has 2 vertices"));
  CHECK_THAT(error_of([&] { stl("solid a\nendsolid a\n", "g.stl"); }),
             Catch::Contains("g.stl") && Catch::Contains("no faces"));
  CHECK_THAT(error_of([&] { stl("  \n", "h.stl"); }), Catch::Contains("h.stl") && Catch::Contains("no faces"));
  CHECK_THAT(error_of([&] { stl("", "i.stl"); }), Catch::Contains("i.stl") && Catch::Contains("no faces"));
}

TEST_CASE("stl: binary errors name the file and the facet", "[io][stl]") {
  const FlatMesh m = tetrahedron();
  CHECK_THAT(error_of([&] { stl(binary_stl(m, "x", 6), "t.stl"); }),
             Catch::Contains("t.stl: facet 4: file ends early") && Catch::Contains("declares 6 facets"));
  CHECK_THAT(error_of([&] { stl(binary_stl(m, "x", 3), "u.stl"); }),
             Catch::Contains("u.stl: unexpected 50 bytes after the last facet"));
  CHECK_THAT(error_of([&] { stl(binary_stl(FlatMesh{}, "x"), "z.stl"); }),
             Catch::Contains("z.stl: no faces"));
  CHECK_THAT(error_of([&] { stl("short", "s.stl"); }),
             Catch::Contains("s.stl: not an STL file") && Catch::Contains("too short"));
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    FlatMesh n = m;
    n.y[3] = bad;  // vertex 3 first appears in facet 1
    CHECK_THAT(error_of([&] { stl(binary_stl(n, "x"), "n.stl"); }),
               Catch::Contains("n.stl: facet 1: vertex coordinate is NaN or infinite"));
  }
}

TEST_CASE("stl: read_mesh and write_mesh know the extension", "[io][stl]") {
  test::TempDir dir;
  write_mesh(dir.file("a.stl"), tetrahedron());
  std::vector<int32_t> lines;
  CHECK(read_mesh(dir.file("a.stl"), &lines).num_faces() == 4);
  CHECK(lines == std::vector<int32_t>(4, 0));  // no lines in a binary file
  std::ofstream(dir.file("b.StL"), std::ios::binary) << ascii_stl(tetrahedron());
  CHECK(read_mesh(dir.file("b.StL")).num_vertices() == 4);
}

TEST_CASE("stl: every data set mesh written as STL reads back with the OBJ's faces (the weld recovers the connectivity)", "[io][stl][dataset]") {
  const fs::path data = test::dataset("");
  if (!fs::is_directory(data)) {
    WARN("skipped: no data set at " << data.string());
    return;
  }
  std::vector<fs::path> objs;
  for (const auto& entry : fs::directory_iterator(data))
    if (entry.path().extension() == ".obj") objs.push_back(entry.path());
  std::sort(objs.begin(), objs.end());
  REQUIRE(!objs.empty());
  test::TempDir dir;
  for (const fs::path& obj : objs) {
    INFO(obj.filename().string());
    const FlatMesh mesh = read_mesh(obj.string());
    const std::string path = dir.file(obj.stem().string() + ".stl");
    write_mesh(path, mesh);
    const FlatMesh back = read_mesh(path);
    CHECK(connectivity_difference(mesh, back, true) == "");
  }
}

// ---------------------------------------------------------- binary OFF ----

TEST_CASE("off binary: a big-endian tetrahedron reads as the tetrahedron", "[io][off]") {
  const FlatMesh m = tetrahedron();
  const FlatMesh back = off(binary_off(m));
  CHECK(back.x == m.x);
  CHECK(back.y == m.y);
  CHECK(back.z == m.z);
  CHECK(back.faces == m.faces);
  // The first count is 00 00 00 04 in the file.
  CHECK(binary_off(m).substr(11, 4) == std::string("\0\0\0\4", 4));
}

TEST_CASE("off binary: vertex normals, colours and texture coordinates, face colours and polygons are read past", "[io][off]") {
  std::string s = "# a comment\nSTCNOFF BINARY\r\n";
  put_i32_be(s, 4), put_i32_be(s, 1), put_i32_be(s, 0);
  const float square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& p : square) {
    put_f32_be(s, p[0]), put_f32_be(s, p[1]), put_f32_be(s, 0.25f);
    for (int k = 0; k < 3 + 4 + 2; ++k) put_f32_be(s, 9.0f);  // normal, colour, texture
  }
  put_i32_be(s, 4);
  for (int k = 0; k < 4; ++k) put_i32_be(s, k);
  put_i32_be(s, 3);
  for (int k = 0; k < 3; ++k) put_f32_be(s, 0.5f);
  const FlatMesh m = off(s);
  CHECK(m.num_vertices() == 4);
  CHECK(m.num_faces() == 2);
  CHECK(m.z == std::vector<double>(4, 0.25));
}

TEST_CASE("off binary: errors name the file and the element", "[io][off]") {
  const FlatMesh m = tetrahedron();
  const std::string good = binary_off(m);
  const std::size_t faces_at = 11 + 12 + 4 * 12;
  CHECK_THAT(error_of([&] { off(good.substr(0, faces_at + 20 + 8), "t.off"); }),
             Catch::Contains("t.off: face 1: file ends early") && Catch::Contains("declares 4 faces"));
  CHECK_THAT(error_of([&] { off(good.substr(0, 11 + 12 + 20), "v.off"); }),
             Catch::Contains("v.off: vertex 1: file ends early") && Catch::Contains("declares 4 vertices"));
  CHECK_THAT(error_of([&] { off(good + "x", "x.off"); }),
             Catch::Contains("x.off: unexpected 1 bytes after the last face"));
  std::string bad_index = good;
  bad_index[faces_at + 20 + 4 + 3] = 9;  // face 1's first index
  CHECK_THAT(error_of([&] { off(bad_index, "i.off"); }),
             Catch::Contains("i.off: face 1: vertex index 9 out of range (4 vertices)"));
  FlatMesh n = m;
  n.x[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(error_of([&] { off(binary_off(n), "n.off"); }),
             Catch::Contains("n.off: vertex 2: vertex coordinate is NaN or infinite"));
  CHECK_THAT(error_of([&] { off(binary_off(m, "4OFF"), "w.off"); }),
             Catch::Contains("unsupported binary OFF variant '4OFF'"));
  std::string small = good;
  small[faces_at + 3] = 2;  // face 0 claims 2 vertices
  CHECK_THAT(error_of([&] { off(small, "s.off"); }), Catch::Contains("s.off: face 0: face has 2 vertices"));
  CHECK_THAT(error_of([&] { off("OFF BINARY\n\0\0", "c.off"); }),
             Catch::Contains("c.off: file ends inside the binary counts"));
}

TEST_CASE("off binary: a polygon with a repeated corner is passed on, as in every reader", "[io][off]") {
  FlatMesh m = tetrahedron();
  m.faces[2] = m.faces[1];  // face 0 becomes 0 2 2
  CHECK(off(binary_off(m)).faces == m.faces);
}

// -------------------------------------------------- STL through the engine ----

namespace {

// The triangles as sorted triples of corner positions, sorted: equal for
// two meshes that differ only in how they number vertices and faces.
std::vector<std::array<std::array<double, 3>, 3>> triangles_by_position(const FlatMesh& m) {
  std::vector<std::array<std::array<double, 3>, 3>> out;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    std::array<std::array<double, 3>, 3> t;
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(m.faces[3 * f + k]);
      t[static_cast<std::size_t>(k)] = {m.x[v], m.y[v], m.z[v]};
    }
    std::sort(t.begin(), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

FlatMesh remeshed(const FlatMesh& input) {
  RemeshOptions options;
  options.quiet = true;
  options.threads = 2;
  Remesher remesher(input, options);
  FixedSchedule schedule;
  remesher.run(schedule);
  return remesher.result();
}

}  // namespace

TEST_CASE("stl: a mesh read from STL remeshes to the same triangles as from OBJ with the same coordinates", "[io][stl][end-to-end]") {
  test::TempDir dir;
  for (const char* name : {"dr_femur.obj", "fd_femur.obj"}) {
    INFO(name);
    FlatMesh mesh = read_mesh(test::bundled(name));
    // STL holds floats: both files get the float coordinates.
    for (auto* axis : {&mesh.x, &mesh.y, &mesh.z})
      for (double& c : *axis) c = static_cast<double>(static_cast<float>(c));
    write_mesh(dir.file("m.obj"), mesh);
    write_mesh(dir.file("m.stl"), mesh);
    const FlatMesh from_obj = remeshed(read_mesh(dir.file("m.obj")));
    const FlatMesh from_stl = remeshed(read_mesh(dir.file("m.stl")));
    CHECK(from_obj.num_faces() == from_stl.num_faces());
    CHECK(triangles_by_position(from_obj) == triangles_by_position(from_stl));
  }
}
