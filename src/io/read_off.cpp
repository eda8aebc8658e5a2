// Geomview OFF reader (ascii): a header keyword, a counts line, one vertex
// per line, then one polygon per line. Variants with per-vertex colours or
// normals (COFF, NOFF, CNOFF, ...) are read by ignoring the extra columns.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>

#include "io/readers.h"
#include "io/text_cursor.h"
#include "io/triangulate_polygon.h"

namespace ninety {
namespace {

// Moves to the next line that holds something other than a comment.
void skip_to_content(TextCursor& in) {
  while (!in.done() && in.at_line_end()) in.next_line();
}

bool is_number_start(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

int64_t parse_count(TextCursor& in, const std::string& path, const char* what) {
  int64_t value = 0;
  const auto status = in.parse_int(value);
  if (status == TextCursor::Parse::missing)
    throw_at_line(path, in.line, std::string("counts line lacks the number of ") + what);
  if (status == TextCursor::Parse::malformed || value < 0)
    throw_at_line(path, in.line,
                  "malformed " + std::string(what) + " count '" + in.peek_token() + "'");
  if (value > INT32_MAX)
    throw_at_line(path, in.line, std::string("too many ") + what + " for 32-bit indices");
  return value;
}

}  // namespace

FlatMesh read_off_buffer(const char* data, std::size_t size, const std::string& path) {
  TextCursor in(data, size);
  skip_to_content(in);
  if (in.done()) throw_in_file(path, "no faces: the file is empty");

  // The header keyword is optional in practice; when present it may carry
  // prefixes (C, N, ST, 4, ...) we can ignore, and the counts may follow it
  // on the same line.
  const std::string header = in.peek_token();
  const bool has_header = header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0;
  if (has_header) {
    in.token();
    if (!in.at_line_end() && !is_number_start(*in.p))
      throw_at_line(path, in.line,
                    "unsupported OFF variant '" + in.peek_token() + "' (only ascii OFF is read)");
    if (in.at_line_end()) {
      in.next_line();
      skip_to_content(in);
      if (in.done()) throw_at_line(path, in.line, "file ends before the counts line");
    }
  } else if (!is_number_start(*in.p)) {
    throw_at_line(path, in.line, "not an OFF file: header is '" + header + "'");
  }
  const int64_t vertex_count = parse_count(in, path, "vertices");
  const int64_t face_count = parse_count(in, path, "faces");
  in.next_line();  // the edge count, if any, means nothing to us

  FlatMesh mesh;
  // Trust the counts only as far as the file could hold them (a vertex line
  // takes at least 6 bytes), so a corrupt header cannot make us allocate
  // terabytes before we notice the truncation.
  const std::size_t plausible = size / 6 + 1;
  const std::size_t reserve_vertices = std::min(static_cast<std::size_t>(vertex_count), plausible);
  mesh.x.reserve(reserve_vertices);
  mesh.y.reserve(reserve_vertices);
  mesh.z.reserve(reserve_vertices);
  mesh.faces.reserve(3 * std::min(static_cast<std::size_t>(face_count), plausible));

  for (int64_t v = 0; v < vertex_count; ++v, in.next_line()) {
    skip_to_content(in);
    if (in.done())
      throw_at_line(path, in.line,
                    "file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                        " vertices");
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const auto status = in.parse_double(c[k]);
      if (status == TextCursor::Parse::missing)
        throw_at_line(path, in.line,
                      "vertex needs 3 coordinates (x y z), found " + std::to_string(k));
      if (status == TextCursor::Parse::malformed)
        throw_at_line(path, in.line, "malformed number '" + in.peek_token() + "' in vertex");
      if (!std::isfinite(c[k]))
        throw_at_line(path, in.line, "vertex coordinate is NaN or infinite");
    }
    mesh.add_vertex(c[0], c[1], c[2]);
  }

  std::vector<int32_t> corners;
  for (int64_t f = 0; f < face_count; ++f, in.next_line()) {
    skip_to_content(in);
    if (in.done())
      throw_at_line(
          path, in.line,
          "file ends after " + std::to_string(f) + " of " + std::to_string(face_count) + " faces");
    int64_t n = 0;
    if (in.parse_int(n) != TextCursor::Parse::ok || n < 0)
      throw_at_line(path, in.line, "malformed face vertex count '" + in.peek_token() + "'");
    if (n < 3)
      throw_at_line(path, in.line,
                    "face has " + std::to_string(n) + " vertices (at least 3 needed)");
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {
      int64_t index = 0;
      const auto status = in.parse_int(index);
      if (status == TextCursor::Parse::missing)
        throw_at_line(
            path, in.line,
            "face lists " + std::to_string(k) + " of its " + std::to_string(n) + " vertex indices");
      if (status == TextCursor::Parse::malformed)
        throw_at_line(path, in.line, "malformed face index '" + in.peek_token() + "'");
      if (index < 0 || index >= vertex_count)
        throw_at_line(path, in.line,
                      "vertex index " + std::to_string(index) + " out of range (" +
                          std::to_string(vertex_count) + " vertices)");
      corners.push_back(static_cast<int32_t>(index));
    }
    // A colour may follow the indices; ignored.
    const std::size_t repeat = first_repeated_corner(corners.data(), corners.size());
    if (repeat != corners.size())
      throw_at_line(path, in.line, "face repeats vertex index " + std::to_string(corners[repeat]));
    triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
  }

  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  return mesh;
}

FlatMesh read_off(std::istream& in, const std::string& path) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return read_off_buffer(text.data(), text.size(), path);
}

}  // namespace ninety
