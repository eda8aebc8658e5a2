// Wavefront OBJ reader: vertices and polygonal faces; everything else in the
// format (texture coordinates, normals, groups, materials, lines) is skipped.
// A face may only use vertices defined above it (as the format intends, and
// as every exporter writes): that lets polygons be triangulated, and indices
// checked, while the file streams past.
#include <cmath>
#include <iterator>
#include <sstream>
#include <string_view>

#include "io/readers.h"
#include "io/text_cursor.h"
#include "io/triangulate_polygon.h"

namespace ninety {
namespace {

// Statements we know and deliberately skip. Any other alphabetic keyword is
// skipped too (OBJ has many rarely used ones, and vendors add their own);
// only lines that cannot be statements at all are errors.
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

// Counts lines starting with "v " and "f " so the arrays are sized once: for
// a file of millions of triangles that saves the regrowth copies and keeps
// peak memory at the final size.
void count_statements(const char* data, std::size_t size, std::size_t& vertices,
                      std::size_t& faces) {
  vertices = faces = 0;
  const char* p = data;
  const char* end = data + size;
  while (p < end) {
    if (p + 1 < end && (p[1] == ' ' || p[1] == '\t')) {
      if (p[0] == 'v') ++vertices;
      if (p[0] == 'f') ++faces;
    }
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (!nl) break;
    p = static_cast<const char*>(nl) + 1;
  }
}

}  // namespace

FlatMesh read_obj_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines) {
  FlatMesh mesh;
  if (face_lines) face_lines->clear();
  {
    std::size_t vertices = 0, faces = 0;
    count_statements(data, size, vertices, faces);
    mesh.x.reserve(vertices);
    mesh.y.reserve(vertices);
    mesh.z.reserve(vertices);
    mesh.faces.reserve(3 * faces);  // exact for triangle meshes
    if (face_lines) face_lines->reserve(faces);
  }

  std::vector<int32_t> corners;  // one polygon, 0-based
  TextCursor in(data, size);
  for (; !in.done(); in.next_line()) {
    if (in.at_line_end()) continue;  // blank line or comment
    const std::string_view keyword = in.token();

    if (keyword == "v") {
      double c[3];
      parse_vertex_xyz(in, path, c);
      // A w or an r g b colour may follow; we have no use for them.
      mesh.add_vertex(c[0], c[1], c[2]);

    } else if (keyword == "f") {
      corners.clear();
      const int64_t defined = static_cast<int64_t>(mesh.num_vertices());
      while (!in.at_line_end()) {
        int64_t index = 0;
        if (in.parse_int(index, "/") != TextCursor::Parse::ok)
          throw_at_line(path, in.line, "malformed face index '" + in.peek_token() + "'");
        // Skip "/texture" and "/normal" parts: a/b, a//c, a/b/c.
        for (int part = 0; part < 2 && !in.done() && *in.p == '/'; ++part) {
          ++in.p;
          int64_t ignored = 0;
          if (!in.done() && *in.p != '/' && !TextCursor::is_space(*in.p) &&
              in.parse_int(ignored, "/") != TextCursor::Parse::ok)
            throw_at_line(path, in.line, "malformed face index '" + in.peek_token() + "'");
        }
        if (!in.at_token_boundary(in.p, nullptr))
          throw_at_line(path, in.line, "malformed face index '" + in.peek_token() + "'");
        // Positive indices count from 1; negative ones count back from the
        // last vertex defined so far.
        const int64_t resolved = index > 0 ? index - 1 : defined + index;
        if (index == 0)
          throw_at_line(path, in.line, "vertex index 0 is invalid (OBJ indices start at 1)");
        if (resolved < 0 || resolved >= defined)
          throw_at_line(path, in.line,
                        "vertex index " + std::to_string(index) + " out of range (" +
                            std::to_string(defined) + " vertices defined so far)");
        corners.push_back(static_cast<int32_t>(resolved));
      }
      if (corners.size() < 3)
        throw_at_line(
            path, in.line,
            "face has " + std::to_string(corners.size()) + " vertices (at least 3 needed)");
      triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
      record_face_lines(face_lines, mesh.num_faces(), in.line);

    } else if (!is_letter(keyword.front())) {
      throw_at_line(
          path, in.line,
          "malformed line: '" + std::string(keyword.substr(0, 40)) + "' is not an OBJ statement");
    }
    // Otherwise vt, vn, vp, o, g, s, usemtl, mtllib, l, p, ...: skipped.
  }

  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  return mesh;
}

FlatMesh read_obj(std::istream& in, const std::string& path, std::vector<int32_t>* face_lines) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return read_obj_buffer(text.data(), text.size(), path, face_lines);
}

}  // namespace ninety
