// Geomview's binary OFF: the header line "[ST][C][N]OFF BINARY", then
// big-endian ("network order") 32-bit values: the counts NVertices NFaces
// NEdges (int32), each vertex as float32 x y z followed by its normal (N, 3
// floats), colour (C, 4 floats) and texture coordinates (ST, 2 floats), each
// face as an int32 vertex count, that many int32 indices, an int32 colour
// count (0 to 4) and that many float32 colour components. Errors name the
// element, from 0 as the indices count: "<path>: face 3: ...".
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "io/readers.h"
#include "io/triangulate_polygon.h"

namespace ninety {
namespace {

uint32_t load_be32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<uint32_t>(b[0]) << 24 | static_cast<uint32_t>(b[1]) << 16 |
         static_cast<uint32_t>(b[2]) << 8 | static_cast<uint32_t>(b[3]);
}

// The 32-bit words of the body, with the element being read for messages.
class Words {
 public:
  Words(const char* p, const char* end, const std::string& path) : p_(p), end_(end), path_(path) {}

  void at(const char* element, int64_t index, int64_t declared) {
    element_ = element, index_ = index, declared_ = declared;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw_in_file(path_, std::string(element_) + " " + std::to_string(index_) + ": " + what);
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_) / 4; }
  void need(std::size_t words) const {
    if (left() < words)
      fail("file ends early (the header declares " + std::to_string(declared_) + " " +
           (std::strcmp(element_, "vertex") == 0 ? "vertices" : "faces") + ")");
  }
  int32_t int32() { return word<int32_t>(); }
  float float32() { return word<float>(); }
  void skip(std::size_t words) {
    need(words);
    p_ += 4 * words;
  }
  // The next big-endian 4-byte word as a T (int32_t or float).
  template <class T>
  T word() {
    need(1);
    const uint32_t bits = load_be32(p_);
    p_ += 4;
    T value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  std::size_t bytes_left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  const char* p_;
  const char* end_;
  const std::string& path_;
  const char* element_ = "counts";
  int64_t index_ = 0, declared_ = 0;
};

}  // namespace

FlatMesh read_off_binary_body(const char* data, std::size_t size, std::size_t body,
                              const std::string& keyword, const std::string& path,
                              std::vector<int32_t>* face_lines) {
  // Which extras each vertex carries, from the keyword's prefixes.
  std::string_view prefix(keyword.data(), keyword.size() - 3);  // without "OFF"
  std::size_t extra_floats = 0;
  if (prefix.substr(0, 2) == "ST") extra_floats += 2, prefix.remove_prefix(2);
  if (prefix.substr(0, 1) == "C") extra_floats += 4, prefix.remove_prefix(1);
  if (prefix.substr(0, 1) == "N") extra_floats += 3, prefix.remove_prefix(1);
  if (!prefix.empty())
    throw_at_line(path, 1,
                  "unsupported binary OFF variant '" + keyword +
                      "' (read: OFF with the prefixes ST, C and N; not 4 or n)");

  Words in(data + body, data + size, path);
  if (in.left() < 3)
    throw_in_file(path, "file ends inside the binary counts (3 int32 after the header line)");
  const int32_t vertex_count = in.int32(), face_count = in.int32();
  in.int32();  // the edge count, unused
  if (vertex_count < 0) throw_in_file(path, "malformed vertex count " + std::to_string(vertex_count));
  if (face_count < 0) throw_in_file(path, "malformed face count " + std::to_string(face_count));

  FlatMesh mesh;
  // Trust the counts only as far as the file could hold them (a vertex is 12
  // bytes at least, a face 20), against a corrupt header's terabytes.
  const std::size_t vertices = static_cast<std::size_t>(vertex_count);
  const std::size_t plausible_vertices = std::min(vertices, in.bytes_left() / 12 + 1);
  mesh.x.reserve(plausible_vertices);
  mesh.y.reserve(plausible_vertices);
  mesh.z.reserve(plausible_vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    in.at("vertex", static_cast<int64_t>(v), vertex_count);
    in.need(3 + extra_floats);
    const double x = in.float32(), y = in.float32(), z = in.float32();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      in.fail("vertex coordinate is NaN or infinite");
    in.skip(extra_floats);
    mesh.add_vertex(x, y, z);
  }

  const std::size_t faces = static_cast<std::size_t>(face_count);
  mesh.faces.reserve(3 * std::min(faces, in.bytes_left() / 20 + 1));
  std::vector<int32_t> corners;
  for (std::size_t f = 0; f < faces; ++f) {
    in.at("face", static_cast<int64_t>(f), face_count);
    const int32_t n = in.int32();
    if (n < 3) in.fail("face has " + std::to_string(n) + " vertices (at least 3 needed)");
    in.need(static_cast<std::size_t>(n) + 1);  // before allocating for them
    corners.clear();
    for (int32_t k = 0; k < n; ++k) {
      const int32_t index = in.int32();
      if (index < 0 || index >= vertex_count)
        in.fail("vertex index " + std::to_string(index) + " out of range (" +
                std::to_string(vertex_count) + " vertices)");
      corners.push_back(index);
    }
    const int32_t colours = in.int32();
    if (colours < 0 || colours > 4)
      in.fail("malformed colour count " + std::to_string(colours) + " (0 to 4 expected)");
    in.skip(static_cast<std::size_t>(colours));
    triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
  }
  if (in.bytes_left() > 0)
    throw_in_file(path, "unexpected " + std::to_string(in.bytes_left()) +
                            " bytes after the last face (the header declares " +
                            std::to_string(face_count) + " faces)");
  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  if (face_lines) face_lines->assign(mesh.num_faces(), 0);  // no lines in a binary body
  return mesh;
}

}  // namespace ninety
