// The per-format mesh readers behind read_mesh(), plus the small pieces they
// share (error formatting, polygon checks). Internal to src/io: include it only
// from the readers and from tests that parse meshes from strings.
//
// Every reader takes the whole file as one buffer (parsing from memory with
// std::from_chars is what makes million-triangle files fast) and a path that is
// only used to name the file in InputError messages.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "io/text_cursor.h"
#include "mesh/flat_mesh.h"
#include "mesh/input_error.h"

namespace ninety {

//
// When `face_lines` is given it is filled with one entry per triangle of the
// result: the 1-based line of the file face it came from (every triangle of
// a split polygon gets the polygon's line), or 0 where lines mean nothing
// (binary PLY, binary OFF, binary STL).
FlatMesh read_obj_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines = nullptr);
FlatMesh read_ply_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines = nullptr);
FlatMesh read_off_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines = nullptr);
// Binary or ascii STL (told apart by the size), corners welded by exact
// position; face lines are the "facet" lines of an ascii file, 0 for binary.
FlatMesh read_stl_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines = nullptr);
// The body of an "OFF BINARY" file (Geomview's binary OFF), starting at
// `body` just past the header line's newline; `keyword` is the header
// keyword ("OFF", "COFF", "NOFF", "STOFF", ...), which says what each vertex
// holds besides x y z. Called by read_off_buffer.
FlatMesh read_off_binary_body(const char* data, std::size_t size, std::size_t body,
                              const std::string& keyword, const std::string& path,
                              std::vector<int32_t>* face_lines);

// Stream front ends: slurp the stream, then parse the buffer.
FlatMesh read_obj(std::istream& in, const std::string& path,
                  std::vector<int32_t>* face_lines = nullptr);
FlatMesh read_ply(std::istream& in, const std::string& path,
                  std::vector<int32_t>* face_lines = nullptr);
FlatMesh read_off(std::istream& in, const std::string& path,
                  std::vector<int32_t>* face_lines = nullptr);
FlatMesh read_stl(std::istream& in, const std::string& path,
                  std::vector<int32_t>* face_lines = nullptr);

// The whole file as bytes; throws InputError "<path>: cannot read file: ..."
std::string read_whole_file(const std::string& path);

// "<path>:<line>: <what>" -- the one message shape for text formats.
[[noreturn]] inline void throw_at_line(const std::string& path, std::size_t line,
                                       const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

// "<path>: <what>" -- for errors that belong to the whole file.
[[noreturn]] inline void throw_in_file(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what);
}

// Gives `line` to the triangles a reader has appended since it last called
// this, i.e. grows `face_lines` to `num_faces` entries (a line past 2^31 - 1
// is recorded as unknown, 0). No-op without `face_lines`.
inline void record_face_lines(std::vector<int32_t>* face_lines, std::size_t num_faces,
                              std::size_t line) {
  if (!face_lines) return;
  const int32_t value =
      line <= static_cast<std::size_t>(INT32_MAX) ? static_cast<int32_t>(line) : 0;
  face_lines->resize(num_faces, value);
}

// The message for a coordinate that parsed as a number too large for a
// double, naming the token as the file spells it.
inline std::string coordinate_out_of_range(const std::string& token) {
  return "coordinate out of range of a double (infinite): '" + token + "'";
}

// Reads the x y z of a text vertex line (OBJ, OFF) at the cursor, throwing
// the located error for a missing, malformed, out-of-range or non-finite one.
inline void parse_vertex_xyz(TextCursor& in, const std::string& path, double c[3]) {
  for (int k = 0; k < 3; ++k) {
    const auto status = in.parse_double(c[k]);
    if (status == TextCursor::Parse::missing)
      throw_at_line(path, in.line, "vertex needs 3 coordinates (x y z), found " + std::to_string(k));
    if (status == TextCursor::Parse::malformed)
      throw_at_line(path, in.line, "malformed number '" + in.peek_token() + "' in vertex");
    if (status == TextCursor::Parse::out_of_range)
      throw_at_line(path, in.line, coordinate_out_of_range(in.peek_token()) + " in vertex");
    if (!std::isfinite(c[k])) throw_at_line(path, in.line, "vertex coordinate is NaN or infinite");
  }
}

}  // namespace ninety
