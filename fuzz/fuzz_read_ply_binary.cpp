// libFuzzer target: the binary PLY body. The first three bytes pick a valid
// binary header, the rest is the body after it, so that every input reaches
// the binary element parsing (the header parser is fuzzed by
// fuzz_read_ply_ascii). Byte 0, bit by bit: 0 big endian (else little);
// 1-2 the coordinate type; 3 a uint list count (else uchar); 4-5 the index
// type; 6 faces before vertices; 7 extra properties (a scalar and a list in
// the vertex, a scalar in the face) and an extra element. Bytes 1 and 2: the
// vertex and face counts.
#include <algorithm>
#include <memory>
#include <string>

#include "fuzz/fuzz_target.h"

namespace {

std::string binary_ply_header(unsigned shape, unsigned vertices, unsigned faces) {
  static const char* const coordinate[] = {"float", "double", "short", "uchar"};
  static const char* const index[] = {"int", "uint", "ushort", "uchar"};
  const bool extra = shape & 128;
  const std::string type = coordinate[(shape >> 1) & 3];
  const std::string vertex = "element vertex " + std::to_string(vertices) + "\n" +
                             (extra ? "property uchar red\nproperty list uchar float n\n" : "") +
                             "property " + type + " x\nproperty " + type + " y\nproperty " + type + " z\n";
  const std::string face = "element face " + std::to_string(faces) + "\n" + (extra ? "property int flags\n" : "") +
                           "property list " + ((shape & 8) ? "uint " : "uchar ") + index[(shape >> 4) & 3] +
                           " vertex_indices\n";
  return std::string("ply\nformat ") + ((shape & 1) ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\ncomment fuzz\n" + ((shape & 64) ? face + vertex : vertex + face) +
         (extra ? "element edge 1\nproperty int vertex1\nproperty list uchar int loop\n" : "") + "end_header\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const std::string header = binary_ply_header(data[0], data[1], data[2]);
  // Exactly the file's size on the heap, so that a read past its end is an
  // ASan report (a std::string would hide one byte behind its terminator).
  const std::size_t n = header.size() + size - 3;
  const std::unique_ptr<char[]> file(new char[n]);
  header.copy(file.get(), header.size());
  std::copy(data + 3, data + size, file.get() + header.size());
  ninety::fuzz::read_valid_mesh(file.get(), n, "fuzz.ply");
  return 0;
}
