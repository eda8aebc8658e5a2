// Geomview OFF reader (ascii): a header keyword, a counts line, one vertex
// per line, then one polygon per line. Variants with per-vertex colours or
// normals (COFF, NOFF, CNOFF, ...) are read by ignoring the extra columns.
// A header "OFF BINARY" hands the rest to read_off_binary.cpp.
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

// The rest of the line from p, up to a comment, for quoting in messages.
std::string line_text(const char* p, const char* end) {
  const char* q = p;
  while (q < end && *q != '\n' && *q != '#') ++q;
  while (q > p && TextCursor::is_space(q[-1])) --q;
  std::string text(p, static_cast<std::size_t>(q - p));
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return text;
}

// Whether the line from p reads as an OFF face: a count n >= 3, then n
// vertex indices in [0, vertex_count), then at most a colour (3 or 4
// numbers). Used only to explain counts that disagree with the file.
bool reads_as_face(const char* p, const char* end, int64_t vertex_count) {
  TextCursor t(p, static_cast<std::size_t>(end - p));
  int64_t n = 0;
  if (t.parse_int(n) != TextCursor::Parse::ok || n < 3) return false;
  for (int64_t k = 0; k < n; ++k) {
    int64_t index = 0;
    if (t.parse_int(index) != TextCursor::Parse::ok || index < 0 || index >= vertex_count)
      return false;
  }
  int extra = 0;
  for (double value = 0; !t.at_line_end(); ++extra)
    if (t.parse_double(value) != TextCursor::Parse::ok) return false;
  return extra == 0 || extra == 3 || extra == 4;
}

// Whether the line from p reads as a vertex and cannot be a face of any
// size: at least 3 numbers, and not "n" followed by n indices (and maybe a
// colour) -- as "2 0 1", a face that is too small, would be.
bool reads_as_vertex(const char* p, const char* end) {
  TextCursor t(p, static_cast<std::size_t>(end - p));
  int64_t tokens = 0;
  for (double value = 0; !t.at_line_end(); ++tokens)
    if (t.parse_double(value) != TextCursor::Parse::ok) return false;
  if (tokens < 3) return false;
  TextCursor first(p, static_cast<std::size_t>(end - p));
  int64_t n = 0;
  if (first.parse_int(n) != TextCursor::Parse::ok || n < 0) return true;
  // (tokens - k, not n + k: n may be as large as int64 allows.)
  return tokens - 1 != n && tokens - 4 != n && tokens - 5 != n;
}

}  // namespace

FlatMesh read_off_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines) {
  if (face_lines) face_lines->clear();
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
    if (!in.at_line_end() && in.peek_token() == "BINARY") {
      in.token();
      // The binary body starts right after the header line's newline.
      if (!in.at_line_end() || (!in.done() && *in.p == '#'))
        throw_at_line(path, in.line,
                      "unexpected '" + in.peek_token() + "' after 'BINARY' on the header line");
      if (!in.done()) ++in.p;  // the '\n'
      return read_off_binary_body(data, size, static_cast<std::size_t>(in.p - data), header, path,
                                  face_lines);
    }
    if (!in.at_line_end() && !is_number_start(*in.p))
      throw_at_line(path, in.line,
                    "unsupported OFF variant '" + in.peek_token() + "' (ascii OFF and 'OFF BINARY' are read)");
    if (in.at_line_end()) {
      in.next_line();
      skip_to_content(in);
      if (in.done()) throw_at_line(path, in.line, "file ends before the counts line");
    }
  } else if (!is_number_start(*in.p)) {
    throw_at_line(path, in.line, "not an OFF file: header is '" + header + "'");
  }
  const std::size_t counts_line = in.line;
  const int64_t vertex_count = parse_count(in, path, "vertices");
  const int64_t face_count = parse_count(in, path, "faces");
  in.next_line();  // the edge count, if any, means nothing to us
  // "... declared by the counts line (line 2)": the counts line is where a
  // file whose parts do not add up is usually wrong, so messages point at it.
  const std::string declared =
      " declared by the counts line (line " + std::to_string(counts_line) + ")";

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

  // When the counts line overstates the vertices, the first face lines are
  // read as vertices (a face line is numbers, like a vertex line). The last
  // vertex lines that read as faces are remembered, to explain the failure
  // (or the unused vertices) that follows.
  int64_t face_like_from = -1;  // first of the trailing vertices that read as faces
  std::size_t face_like_line = 0;
  std::string face_like_text;
  auto overstated_vertices = [&] {
    return InputError(path + ":" + std::to_string(face_like_line) + ": expected vertex " +
                      std::to_string(face_like_from + 1) + " of " + std::to_string(vertex_count) +
                      declared + ", found a face line ('" + face_like_text + "')");
  };

  for (int64_t v = 0; v < vertex_count; ++v, in.next_line()) {
    skip_to_content(in);
    if (in.done()) {
      if (face_like_from >= 0) throw overstated_vertices();
      throw_at_line(path, in.line,
                    "file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                        " vertices" + declared);
    }
    const char* line_start = in.p;
    double c[3];
    parse_vertex_xyz(in, path, c);
    // Plain vertex lines hold three numbers; only a longer one can be a face.
    if (in.at_line_end() || !reads_as_face(line_start, in.end, vertex_count)) {
      face_like_from = -1;
    } else if (face_like_from < 0) {
      face_like_from = v;
      face_like_line = in.line;
      face_like_text = line_text(line_start, in.end);
    }
    mesh.add_vertex(c[0], c[1], c[2]);
  }

  // Every face error is made here, to explain it by the counts line when
  // that is the likelier story.
  int64_t f = 0;
  const char* face_start = nullptr;
  // Misread face lines are used by no face (the real faces only know the
  // real vertices).
  auto face_lines_misread = [&] {
    return face_like_from >= 0 &&
           std::none_of(mesh.faces.begin(), mesh.faces.end(),
                        [&](int32_t index) { return index >= face_like_from; });
  };
  auto face_error = [&](const std::string& what) {
    if (face_lines_misread()) return overstated_vertices();
    const std::string at = path + ":" + std::to_string(in.line) + ": ";
    if (f == 0 && face_start && reads_as_vertex(face_start, in.end))
      return InputError(at + "expected face 1 of " + std::to_string(face_count) + declared +
                        ", found a vertex line ('" + line_text(face_start, in.end) +
                        "'); the counts line declared only " + std::to_string(vertex_count) +
                        " vertices");
    return InputError(at + what);
  };

  if (face_lines) face_lines->reserve(std::min(static_cast<std::size_t>(face_count), plausible));
  std::vector<int32_t> corners;
  for (; f < face_count; ++f, in.next_line()) {
    skip_to_content(in);
    face_start = in.done() ? nullptr : in.p;
    if (in.done())
      throw face_error("file ends after " + std::to_string(f) + " of " +
                       std::to_string(face_count) + " faces" + declared);
    int64_t n = 0;
    if (in.parse_int(n) != TextCursor::Parse::ok || n < 0)
      throw face_error("malformed face vertex count '" + in.peek_token() + "'");
    if (n < 3) throw face_error("face has " + std::to_string(n) + " vertices (at least 3 needed)");
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {
      int64_t index = 0;
      const auto status = in.parse_int(index);
      if (status == TextCursor::Parse::missing)
        throw face_error("face lists " + std::to_string(k) + " of its " + std::to_string(n) +
                         " vertex indices");
      if (status != TextCursor::Parse::ok)
        throw face_error("malformed face index '" + in.peek_token() + "'");
      if (index < 0 || index >= vertex_count)
        throw face_error("vertex index " + std::to_string(index) + " out of range (" +
                         std::to_string(vertex_count) + " vertices)");
      corners.push_back(static_cast<int32_t>(index));
    }
    // A colour may follow the indices; ignored.
    triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
    record_face_lines(face_lines, mesh.num_faces(), in.line);
  }

  // Even when the faces did not run out (the counts line also understated
  // them), unused vertices that read as faces betray the overstated count.
  if (face_lines_misread()) throw overstated_vertices();

  // Anything after the last declared face means the counts line understates
  // the faces (or the vertices): refuse rather than drop it.
  skip_to_content(in);
  if (!in.done())
    throw_at_line(path, in.line,
                  "unexpected data after the last face ('" + line_text(in.p, in.end) +
                      "'): the counts line (line " + std::to_string(counts_line) + ") declared " +
                      std::to_string(face_count) + " faces");

  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  return mesh;
}

FlatMesh read_off(std::istream& in, const std::string& path, std::vector<int32_t>* face_lines) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return read_off_buffer(text.data(), text.size(), path, face_lines);
}

}  // namespace ninety
