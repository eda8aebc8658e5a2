// Stanford PLY reader: ascii, binary_little_endian and binary_big_endian.
// Takes x, y, z from the "vertex" element (any scalar type) and the
// vertex_indices (or vertex_index) list from the "face" element; every other
// property and element is read past and dropped.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>

#include "io/readers.h"
#include "io/text_cursor.h"
#include "io/triangulate_polygon.h"

namespace ninety {
namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool parse_scalar(std::string_view name, Scalar& type) {
  struct Name {
    const char* name;
    Scalar type;
  };
  static const Name names[] = {
      {"char", Scalar::int8},       {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
      {"uint8", Scalar::uint8},     {"short", Scalar::int16},     {"int16", Scalar::int16},
      {"ushort", Scalar::uint16},   {"uint16", Scalar::uint16},   {"int", Scalar::int32},
      {"int32", Scalar::int32},     {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
      {"float", Scalar::float32},   {"float32", Scalar::float32}, {"double", Scalar::float64},
      {"float64", Scalar::float64},
  };
  for (const Name& n : names)
    if (name == n.name) {
      type = n.type;
      return true;
    }
  return false;
}

std::size_t scalar_size(Scalar t) {
  switch (t) {
    case Scalar::int8:
    case Scalar::uint8: return 1;
    case Scalar::int16:
    case Scalar::uint16: return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32: return 4;
    case Scalar::float64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::uint8;  // lists only
  Scalar type = Scalar::float32;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
  std::size_t header_line = 0;
};

enum class Encoding { ascii, little_endian, big_endian };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;  // bytes from the start of the file
  std::size_t body_line = 0;    // line number where an ascii body starts
};

Header parse_header(const char* data, std::size_t size, const std::string& path) {
  TextCursor in(data, size);
  if (in.token() != "ply") throw_at_line(path, 1, "not a PLY file (it does not start with 'ply')");
  in.next_line();
  Header header;
  bool have_format = false;
  for (;; in.next_line()) {
    if (in.done()) throw_at_line(path, in.line, "file ends inside the PLY header");
    const std::string_view keyword = in.token();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      const std::string_view format = in.token();
      if (format == "ascii")
        header.encoding = Encoding::ascii;
      else if (format == "binary_little_endian")
        header.encoding = Encoding::little_endian;
      else if (format == "binary_big_endian")
        header.encoding = Encoding::big_endian;
      else
        throw_at_line(path, in.line, "unknown PLY format '" + std::string(format) + "'");
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      element.name = std::string(in.token());
      element.header_line = in.line;
      if (element.name.empty()) throw_at_line(path, in.line, "element without a name");
      if (in.parse_int(element.count) != TextCursor::Parse::ok || element.count < 0)
        throw_at_line(path, in.line, "malformed count for element '" + element.name + "'");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw_at_line(path, in.line, "property before any element");
      Property property;
      std::string_view type = in.token();
      if (type == "list") {
        property.is_list = true;
        const std::string_view count_type = in.token();
        if (!parse_scalar(count_type, property.count_type))
          throw_at_line(path, in.line, "unknown property type '" + std::string(count_type) + "'");
        if (property.count_type == Scalar::float32 || property.count_type == Scalar::float64)
          throw_at_line(path, in.line, "list count type must be an integer type");
        type = in.token();
      }
      if (!parse_scalar(type, property.type))
        throw_at_line(path, in.line, "unknown property type '" + std::string(type) + "'");
      property.name = std::string(in.token());
      if (property.name.empty()) throw_at_line(path, in.line, "property without a name");
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      if (!have_format) throw_at_line(path, in.line, "PLY header has no format line");
      in.next_line();  // the body starts right after this line's '\n'
      header.body_offset = static_cast<std::size_t>(in.p - data);
      header.body_line = in.line;
      return header;
    } else {
      throw_at_line(path, in.line, "unknown PLY header line '" + std::string(keyword) + "'");
    }
  }
}

// Where we are in the body, for error messages: "face 17".
struct Place {
  const std::string* path;
  const Element* element = nullptr;
  int64_t index = 0;
};

template <class T>
double load(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return static_cast<double>(value);
}

// Reads scalars from a binary body. Every value is widened to double, which
// holds every PLY scalar type exactly (32-bit integers included).
class BinaryReader {
 public:
  BinaryReader(const char* p, const char* end, bool swap) : p_(p), end_(end), swap_(swap) {}

  std::string where(const Place& place) const {
    return *place.path + ": " + place.element->name + " " + std::to_string(place.index) + ": ";
  }

  double read(Scalar t, const Place& place) {
    const std::size_t n = scalar_size(t);
    if (static_cast<std::size_t>(end_ - p_) < n) truncated(place);
    unsigned char bytes[8];
    std::memcpy(bytes, p_, n);
    p_ += n;
    if (swap_)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
    switch (t) {
      case Scalar::int8: return load<int8_t>(bytes);
      case Scalar::uint8: return load<uint8_t>(bytes);
      case Scalar::int16: return load<int16_t>(bytes);
      case Scalar::uint16: return load<uint16_t>(bytes);
      case Scalar::int32: return load<int32_t>(bytes);
      case Scalar::uint32: return load<uint32_t>(bytes);
      case Scalar::float32: return load<float>(bytes);
      case Scalar::float64: return load<double>(bytes);
    }
    return 0;
  }

  // The line the next element starts on: none in a binary body.
  std::size_t next_line_number() const { return 0; }

  void skip(Scalar t, std::size_t count, const Place& place) {
    const std::size_t n = scalar_size(t) * count;
    if (static_cast<std::size_t>(end_ - p_) < n) truncated(place);
    p_ += n;
  }

 private:
  [[noreturn]] void truncated(const Place& place) const {
    throw InputError(where(place) + "file ends early (the header declares " +
                     std::to_string(place.element->count) + " " + place.element->name +
                     " elements)");
  }
  const char* p_;
  const char* end_;
  bool swap_;
};

// Reads scalars from an ascii body: whitespace-separated numbers, normally
// one element per line, though we do not insist on the line breaks.
class AsciiReader {
 public:
  AsciiReader(const char* p, const char* end, std::size_t line)
      : in_(p, static_cast<std::size_t>(end - p)) {
    in_.line = line;
  }

  std::string where(const Place& place) const {
    return *place.path + ":" + std::to_string(in_.line) + ": " + place.element->name + " " +
           std::to_string(place.index) + ": ";
  }

  double read(Scalar, const Place& place) {
    in_.skip_space_and_comments();
    if (in_.done())
      throw InputError(where(place) + "file ends early (the header declares " +
                       std::to_string(place.element->count) + " " + place.element->name +
                       " elements)");
    double value = 0;
    const auto status = in_.parse_double(value);
    if (status == TextCursor::Parse::out_of_range)
      throw InputError(where(place) + (place.element->name == "vertex"
                                           ? coordinate_out_of_range(in_.peek_token())
                                           : "number out of range of a double (infinite): '" +
                                                 in_.peek_token() + "'"));
    if (status != TextCursor::Parse::ok)
      throw InputError(where(place) + "malformed number '" + in_.peek_token() + "'");
    return value;
  }

  // The line the next element starts on (past blank lines and comments).
  std::size_t next_line_number() {
    in_.skip_space_and_comments();
    return in_.line;
  }

  void skip(Scalar t, std::size_t count, const Place& place) {
    for (std::size_t i = 0; i < count; ++i) read(t, place);
  }

 private:
  TextCursor in_;
};

// A list length or vertex index must be a whole number (ascii files could
// spell "3.5"); returns it, or -1 when it is not.
int64_t as_integer(double value) {
  if (!(value >= -9.0e15 && value <= 9.0e15) || value != std::floor(value)) return -1;
  return static_cast<int64_t>(value);
}

template <class Reader>
void read_body(Reader& reader, const Header& header, std::size_t body_size, const std::string& path,
               FlatMesh& mesh, std::vector<int32_t>* face_lines) {
  const Element* vertex_element = nullptr;
  for (const Element& e : header.elements)
    if (e.name == "vertex") vertex_element = &e;
  if (!vertex_element) throw_in_file(path, "PLY header declares no vertex element");
  if (vertex_element->count > INT32_MAX)
    throw_at_line(path, vertex_element->header_line, "too many vertices for 32-bit indices");
  const int64_t vertex_count = vertex_element->count;

  // Faces read before the vertices (legal, if odd) wait here until there
  // are positions to triangulate them with.
  std::vector<int32_t> pending_corners;
  std::vector<std::size_t> pending_sizes;
  std::vector<std::size_t> pending_lines;
  bool vertices_read = false;

  std::vector<int32_t> corners;
  Place place{&path};
  for (const Element& element : header.elements) {
    place.element = &element;
    const std::size_t n_props = element.properties.size();

    if (&element == vertex_element) {
      // Which property feeds which coordinate (-1: dropped).
      std::vector<int> axis(n_props, -1);
      bool seen[3] = {false, false, false};
      for (std::size_t i = 0; i < n_props; ++i) {
        const Property& p = element.properties[i];
        const int a = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
        if (a >= 0 && !p.is_list) axis[i] = a, seen[a] = true;
      }
      for (int a = 0; a < 3; ++a)
        if (!seen[a])
          throw_at_line(path, element.header_line,
                        std::string("vertex element has no property '") + "xyz"[a] + "'");
      const std::size_t count = static_cast<std::size_t>(element.count);
      // Every property takes at least a byte, so a corrupt count cannot make
      // us reserve more than the file could hold.
      const std::size_t plausible = std::min(count, body_size / n_props + 1);
      mesh.x.reserve(plausible);
      mesh.y.reserve(plausible);
      mesh.z.reserve(plausible);
      for (std::size_t v = 0; v < count; ++v) {
        place.index = static_cast<int64_t>(v);
        double c[3] = {0, 0, 0};
        for (std::size_t i = 0; i < n_props; ++i) {
          const Property& p = element.properties[i];
          if (p.is_list) {
            const int64_t len = as_integer(reader.read(p.count_type, place));
            if (len < 0) throw InputError(reader.where(place) + "malformed list length");
            reader.skip(p.type, static_cast<std::size_t>(len), place);
          } else if (axis[i] >= 0) {
            c[axis[i]] = reader.read(p.type, place);
          } else {
            reader.skip(p.type, 1, place);
          }
        }
        if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
          throw InputError(reader.where(place) + "vertex coordinate is NaN or infinite");
        mesh.add_vertex(c[0], c[1], c[2]);
      }
      vertices_read = true;
      for (std::size_t i = 0, offset = 0; i < pending_sizes.size(); offset += pending_sizes[i++]) {
        triangulate_polygon(mesh.x, mesh.y, mesh.z, pending_corners.data() + offset,
                            pending_sizes[i], mesh.faces);
        record_face_lines(face_lines, mesh.num_faces(), pending_lines[i]);
      }
      pending_corners = {};
      pending_sizes = {};
      pending_lines = {};

    } else if (element.name == "face") {
      int indices = -1;
      for (std::size_t i = 0; i < n_props; ++i) {
        const Property& p = element.properties[i];
        if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
          indices = static_cast<int>(i);
      }
      if (indices < 0)
        throw_at_line(path, element.header_line,
                      "face element has no 'vertex_indices' list property");
      // A face takes at least 4 bytes (a count and three one-byte indices).
      mesh.faces.reserve(mesh.faces.size() +
                         3 * std::min(static_cast<std::size_t>(element.count), body_size / 4 + 1));
      for (int64_t f = 0; f < element.count; ++f) {
        place.index = f;
        const std::size_t line = reader.next_line_number();
        for (std::size_t i = 0; i < n_props; ++i) {
          const Property& p = element.properties[i];
          if (!p.is_list) {
            reader.skip(p.type, 1, place);
            continue;
          }
          const int64_t len = as_integer(reader.read(p.count_type, place));
          if (len < 0) throw InputError(reader.where(place) + "malformed list length");
          if (static_cast<int>(i) != indices) {
            reader.skip(p.type, static_cast<std::size_t>(len), place);
            continue;
          }
          if (len < 3)
            throw InputError(reader.where(place) + "face has " + std::to_string(len) +
                             " vertices (at least 3 needed)");
          corners.clear();
          for (int64_t k = 0; k < len; ++k) {
            const double value = reader.read(p.type, place);
            const int64_t index = as_integer(value);
            if (index < 0 || index >= vertex_count) {
              std::ostringstream spelled;
              spelled.precision(17);
              spelled << value;
              throw InputError(reader.where(place) + "vertex index " + spelled.str() +
                               " out of range (" + std::to_string(vertex_count) + " vertices)");
            }
            corners.push_back(static_cast<int32_t>(index));
          }
          if (vertices_read || corners.size() == 3) {
            triangulate_polygon(mesh.x, mesh.y, mesh.z, corners.data(), corners.size(), mesh.faces);
            record_face_lines(face_lines, mesh.num_faces(), line);
          } else {
            pending_corners.insert(pending_corners.end(), corners.begin(), corners.end());
            pending_sizes.push_back(corners.size());
            pending_lines.push_back(line);
          }
        }
      }

    } else if (n_props > 0) {  // an element we have no use for: read past it
      for (int64_t e = 0; e < element.count; ++e) {
        place.index = e;
        for (const Property& p : element.properties) {
          std::size_t len = 1;
          if (p.is_list) {
            const int64_t n = as_integer(reader.read(p.count_type, place));
            if (n < 0) throw InputError(reader.where(place) + "malformed list length");
            len = static_cast<std::size_t>(n);
          }
          reader.skip(p.type, len, place);
        }
      }
    }
  }
}

// The layout nearly every binary PLY has (ours among them), read without a
// per-value dispatch: a vertex element of scalars with float or double x, y,
// z, then a face element whose only property is a list of int or uint
// indices, every face a triangle. It was most of the reading time of a 1M
// triangle file (a generic read and conversion per value). Returns false,
// having read nothing into `mesh`, for any other layout and for any
// element the loop cannot take as it is (a polygon, an index out of
// range, a coordinate NaN or infinite, a file that ends early): the
// general reader then reads the body and says what is wrong, if anything.
bool read_triangle_body_fast(const char* body, const char* end, const Header& header, bool swap,
                             FlatMesh& mesh, std::vector<int32_t>* face_lines) {
  if (header.elements.size() != 2) return false;
  const Element& vertices = header.elements[0];
  const Element& faces = header.elements[1];
  if (vertices.name != "vertex" || faces.name != "face" || vertices.count > INT32_MAX) return false;
  std::size_t stride = 0, offset[3] = {0, 0, 0};
  Scalar type[3] = {Scalar::float32, Scalar::float32, Scalar::float32};
  int seen[3] = {0, 0, 0};
  for (const Property& p : vertices.properties) {
    if (p.is_list) return false;
    const int a = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
    if (a >= 0) {
      if (p.type != Scalar::float32 && p.type != Scalar::float64) return false;
      offset[a] = stride;
      type[a] = p.type;
      ++seen[a];
    }
    stride += scalar_size(p.type);
  }
  if (seen[0] != 1 || seen[1] != 1 || seen[2] != 1) return false;
  if (faces.properties.size() != 1) return false;
  const Property& list = faces.properties[0];
  if (!list.is_list || (list.name != "vertex_indices" && list.name != "vertex_index") ||
      (list.count_type != Scalar::uint8 && list.count_type != Scalar::int8) ||
      (list.type != Scalar::int32 && list.type != Scalar::uint32))
    return false;
  const auto nv = static_cast<std::size_t>(vertices.count), nf = static_cast<std::size_t>(faces.count);
  constexpr std::size_t kFaceBytes = 1 + 3 * 4;
  const auto available = static_cast<std::size_t>(end - body);
  if (nv > available / std::max<std::size_t>(stride, 1) || nf > (available - nv * stride) / kFaceBytes) return false;

  auto copy_bytes = [swap](const char* at, std::size_t n, unsigned char* bytes) {
    std::memcpy(bytes, at, n);
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
  };
  auto coordinate = [&](const char* at, Scalar t) {
    unsigned char bytes[8];
    if (t == Scalar::float64) {
      copy_bytes(at, 8, bytes);
      double d;
      std::memcpy(&d, bytes, 8);
      return d;
    }
    copy_bytes(at, 4, bytes);
    float f;
    std::memcpy(&f, bytes, 4);
    return static_cast<double>(f);
  };
  // Fixed-size records: both loops are cut into blocks decoded side by side,
  // so decoding a large file runs on every thread. Any block that meets
  // something it cannot take makes the whole read fall back.
  constexpr std::size_t kGrain = std::size_t{1} << 14;
  std::atomic<bool> taken{true};
  FlatMesh out;
  out.x.resize(nv);
  out.y.resize(nv);
  out.z.resize(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    const char* p = body + r.begin() * stride;
    for (std::size_t v = r.begin(); v < r.end(); ++v, p += stride) {
      const double c[3] = {coordinate(p + offset[0], type[0]), coordinate(p + offset[1], type[1]),
                           coordinate(p + offset[2], type[2])};
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2])) {
        taken.store(false, std::memory_order_relaxed);
        return;
      }
      out.x[v] = c[0];
      out.y[v] = c[1];
      out.z[v] = c[2];
    }
  });
  if (!taken.load()) return false;
  const char* face_records = body + nv * stride;
  out.faces.resize(3 * nf);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    const char* p = face_records + r.begin() * kFaceBytes;
    for (std::size_t f = r.begin(); f < r.end(); ++f, p += kFaceBytes) {
      if (static_cast<unsigned char>(p[0]) != 3) {
        taken.store(false, std::memory_order_relaxed);
        return;
      }
      int32_t* corners = &out.faces[3 * f];
      for (int k = 0; k < 3; ++k) {
        unsigned char bytes[4];
        copy_bytes(p + 1 + 4 * k, 4, bytes);
        uint32_t index;
        std::memcpy(&index, bytes, 4);
        // An int32 index below zero reads as a uint32 above INT32_MAX: out of range either way.
        if (index >= nv) {
          taken.store(false, std::memory_order_relaxed);
          return;
        }
        corners[k] = static_cast<int32_t>(index);
      }
    }
  });
  if (!taken.load()) return false;
  mesh = std::move(out);
  if (face_lines) face_lines->assign(nf, 0);  // no lines in a binary body, as record_face_lines
  return true;
}

bool host_is_little_endian() {
  const uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

FlatMesh read_ply_buffer(const char* data, std::size_t size, const std::string& path,
                         std::vector<int32_t>* face_lines) {
  if (face_lines) face_lines->clear();
  const Header header = parse_header(data, size, path);
  FlatMesh mesh;
  const char* body = data + header.body_offset;
  const char* end = data + size;
  if (header.encoding == Encoding::ascii) {
    AsciiReader reader(body, end, header.body_line);
    read_body(reader, header, static_cast<std::size_t>(end - body), path, mesh, face_lines);
  } else {
    const bool file_little = header.encoding == Encoding::little_endian;
    const bool swap = file_little != host_is_little_endian();
    if (!read_triangle_body_fast(body, end, header, swap, mesh, face_lines)) {
      BinaryReader reader(body, end, swap);
      read_body(reader, header, static_cast<std::size_t>(end - body), path, mesh, face_lines);
    }
  }
  if (mesh.num_faces() == 0) throw_in_file(path, "no faces: the mesh is empty");
  return mesh;
}

FlatMesh read_ply(std::istream& in, const std::string& path, std::vector<int32_t>* face_lines) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return read_ply_buffer(text.data(), text.size(), path, face_lines);
}

}  // namespace ninety
