// STL reader, binary and ascii. An STL file is a soup of triangles, each
// with its own three corners; corners at the same position are welded into
// one vertex (PositionWelder), so the mesh gets its connectivity back. The
// facet normals are ignored: the winding says the same, and exporters often
// write zeros or NaN there.
//
// Binary: an 80-byte header, a little-endian uint32 facet count, then 50
// bytes a facet (a normal, three corners as float32 x y z, a 2-byte
// attribute). Ascii: "solid name", then "facet normal nx ny nz / outer loop /
// vertex x y z (3 times) / endloop / endfacet" per facet, then "endsolid";
// several solids may follow one another. Many binary files start with
// "solid" too, so the size is what decides (see is_binary).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>

#include "io/readers.h"
#include "io/triangulate_polygon.h"
#include "io/weld_positions.h"

namespace ninety {
namespace {

constexpr std::size_t kHeaderBytes = 84, kFacetBytes = 50;

uint32_t facet_count(const char* data) {
  const auto* b = reinterpret_cast<const unsigned char*>(data + 80);
  return static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 |
         static_cast<uint32_t>(b[2]) << 16 | static_cast<uint32_t>(b[3]) << 24;
}

float load_float_le(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  const uint32_t bits = static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 |
                        static_cast<uint32_t>(b[2]) << 16 | static_cast<uint32_t>(b[3]) << 24;
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// The UTF-8 byte order mark some editors put before "solid".
std::size_t bom_bytes(const char* data, std::size_t size) {
  return size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
}

bool starts_with_solid(const char* data, std::size_t size) {
  std::size_t i = bom_bytes(data, size);
  while (i < size && TextCursor::is_space(data[i])) ++i;
  if (size - i < 5) return false;
  for (std::size_t k = 0; k < 5; ++k)
    if ((data[i + k] | 0x20) != "solid"[k]) return false;
  return true;
}

// Binary when the facet count accounts for the file's size exactly (whatever
// the header says: exporters write "solid ..." there too), or when the file
// does not start with "solid", or when its first bytes are not text (a
// binary file with a "solid" header that is truncated or padded, so that the
// error says what is wrong with it as a binary file).
bool is_binary(const char* data, std::size_t size) {
  if (size >= kHeaderBytes &&
      kHeaderBytes + kFacetBytes * static_cast<uint64_t>(facet_count(data)) == size)
    return true;
  if (!starts_with_solid(data, size)) return true;
  const std::size_t probe = std::min<std::size_t>(size, 1024);
  for (std::size_t i = bom_bytes(data, size); i < probe; ++i) {
    const auto c = static_cast<unsigned char>(data[i]);
    if (c < 0x20 && !TextCursor::is_space(static_cast<char>(c))) return true;
  }
  return false;
}

FlatMesh read_binary(const char* data, std::size_t size, const std::string& path,
                     std::vector<int32_t>* face_lines) {
  if (size < kHeaderBytes)
    throw_in_file(path, "not an STL file: " + std::to_string(size) +
                            " bytes, too short for a binary STL (84-byte header) and not "
                            "ascii STL (which starts with 'solid')");
  const uint64_t count = facet_count(data);
  if (count == 0) throw_in_file(path, "no faces: the mesh is empty (the header declares 0 facets)");
  const uint64_t held = (size - kHeaderBytes) / kFacetBytes;
  if (held < count)
    throw_in_file(path, "facet " + std::to_string(held) + ": file ends early (the header declares " +
                            std::to_string(count) + " facets, " +
                            std::to_string(kHeaderBytes + kFacetBytes * count) + " bytes; the file has " +
                            std::to_string(size) + ")");
  if (held > count || (size - kHeaderBytes) % kFacetBytes != 0)
    throw_in_file(path, "unexpected " + std::to_string(size - kHeaderBytes - kFacetBytes * count) +
                            " bytes after the last facet (the header declares " +
                            std::to_string(count) + " facets)");

  FlatMesh mesh;
  // A closed mesh has about half as many vertices as triangles.
  const std::size_t facets = static_cast<std::size_t>(count);
  PositionWelder weld(mesh, facets / 2 + 3);
  mesh.x.reserve(facets / 2 + 3);
  mesh.y.reserve(facets / 2 + 3);
  mesh.z.reserve(facets / 2 + 3);
  mesh.faces.resize(3 * facets);
  const char* p = data + kHeaderBytes;
  for (std::size_t f = 0; f < facets; ++f, p += kFacetBytes) {
    for (int k = 0; k < 3; ++k) {
      const char* corner = p + 12 + 12 * k;  // past the normal
      // float -> double is exact.
      const double x = load_float_le(corner), y = load_float_le(corner + 4),
                   z = load_float_le(corner + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw_in_file(path, "facet " + std::to_string(f) + ": vertex coordinate is NaN or infinite");
      const int32_t v = weld.index_of(x, y, z);
      if (v < 0)
        throw_in_file(path, "facet " + std::to_string(f) + ": too many vertices for 32-bit indices");
      mesh.faces[3 * f + static_cast<std::size_t>(k)] = v;
    }
  }
  if (face_lines) face_lines->assign(facets, 0);  // no lines in a binary file
  return mesh;
}

// Whitespace-separated tokens across lines (ascii STL's line breaks carry
// no meaning), with the line of each for messages.
class Tokens {
 public:
  Tokens(const char* data, std::size_t size) : in_(data, size) {}

  // The next token, empty at the end of the file; line() is its line.
  std::string_view next() {
    skip_space();
    token_line_ = in_.line;
    const char* start = in_.p;
    while (in_.p < in_.end && !TextCursor::is_space(*in_.p)) ++in_.p;
    return std::string_view(start, static_cast<std::size_t>(in_.p - start));
  }
  std::size_t line() const { return token_line_; }
  // Skips the rest of the current line (a solid's name).
  void skip_line() {
    while (in_.p < in_.end && *in_.p != '\n') ++in_.p;
  }
  bool done() {
    skip_space();
    return in_.done();
  }

 private:
  void skip_space() {
    while (in_.p < in_.end && TextCursor::is_space(*in_.p)) {
      if (*in_.p == '\n') ++in_.line;
      ++in_.p;
    }
  }
  TextCursor in_;
  std::size_t token_line_ = 1;
};

bool same_word(std::string_view token, std::string_view word) {  // case-insensitive
  if (token.size() != word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if ((token[i] | 0x20) != word[i]) return false;
  return true;
}

std::string quoted(std::string_view token) {
  if (token.empty()) return "the end of the file";
  std::string text(token.substr(0, 40));
  if (token.size() > 40) text += "...";
  return "'" + text + "'";
}

FlatMesh read_ascii(const char* data, std::size_t size, const std::string& path,
                    std::vector<int32_t>* face_lines) {
  const std::size_t bom = bom_bytes(data, size);
  Tokens in(data + bom, size - bom);
  if (in.done()) throw_in_file(path, "no faces: the file is empty");
  FlatMesh mesh;
  // An ascii facet takes at least ~100 bytes; a closed mesh has about half
  // as many vertices as facets.
  PositionWelder weld(mesh, size / 200);
  auto expect = [&](std::string_view word) {
    const std::string_view token = in.next();
    if (!same_word(token, word))
      throw_at_line(path, in.line(), "expected '" + std::string(word) + "', found " + quoted(token));
  };
  std::vector<int32_t> corners;
  while (!in.done()) {
    expect("solid");
    in.skip_line();  // the name, if any
    for (;;) {
      const std::string_view keyword = in.next();
      if (same_word(keyword, "endsolid")) {
        in.skip_line();
        break;
      }
      if (!same_word(keyword, "facet"))
        throw_at_line(path, in.line(),
                      "expected 'facet' or 'endsolid', found " + quoted(keyword));
      const std::size_t facet_line = in.line();
      expect("normal");
      for (int k = 0; k < 3; ++k)  // ignored, and not checked: NaN normals are common
        if (in.next().empty()) throw_at_line(path, in.line(), "file ends inside a facet normal");
      expect("outer");
      expect("loop");
      corners.clear();
      for (;;) {
        const std::string_view word = in.next();
        if (same_word(word, "endloop")) break;
        if (!same_word(word, "vertex"))
          throw_at_line(path, in.line(), "expected 'vertex' or 'endloop', found " + quoted(word));
        double c[3];
        for (int k = 0; k < 3; ++k) {
          const std::string_view token = in.next();
          TextCursor number(token.data(), token.size());
          const auto status = token.empty() ? TextCursor::Parse::missing : number.parse_double(c[k]);
          if (status == TextCursor::Parse::missing || status == TextCursor::Parse::malformed)
            throw_at_line(path, in.line(),
                          "vertex needs 3 coordinates (x y z), found " + quoted(token));
          if (status == TextCursor::Parse::out_of_range)
            throw_at_line(path, in.line(), coordinate_out_of_range(std::string(token)) + " in vertex");
          if (!std::isfinite(c[k]))
            throw_at_line(path, in.line(), "vertex coordinate is NaN or infinite");
        }
        const int32_t v = weld.index_of(c[0], c[1], c[2]);
        if (v < 0) throw_at_line(path, in.line(), "too many vertices for 32-bit indices");
        corners.push_back(v);
      }
      if (corners.size() < 3)
        throw_at_line(path, in.line(),
                      "facet has " + std::to_string(corners.size()) + " vertices (at least 3 needed)");
      // Three corners as the format has it; an exporter's polygon is split.
      triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
      record_face_lines(face_lines, mesh.num_faces(), facet_line);
      expect("endfacet");
    }
  }
  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  return mesh;
}

}  // namespace

FlatMesh read_stl_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines) {
  if (face_lines) face_lines->clear();
  std::size_t blank = 0;  // stops at the first byte of anything else
  while (blank < size && TextCursor::is_space(data[blank])) ++blank;
  if (blank == size) throw_in_file(path, "no faces: the file is empty");
  return is_binary(data, size) ? read_binary(data, size, path, face_lines)
                               : read_ascii(data, size, path, face_lines);
}

FlatMesh read_stl(std::istream& in, const std::string& path, std::vector<int32_t>* face_lines) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  return read_stl_buffer(bytes.data(), bytes.size(), path, face_lines);
}

}  // namespace ninety
