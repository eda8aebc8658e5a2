// libFuzzer target: every reader (OBJ, PLY ascii/binary, OFF) on arbitrary
// bytes, then validation and statistics on whatever parses. The only
// acceptable failure is an InputError; anything else (a crash, a sanitizer
// report, another exception) is a bug. The first byte picks the format.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_stats.h"
#include "quality/mesh_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kNames[] = {"fuzz.obj", "fuzz.ply", "fuzz.off"};
  const std::string name = kNames[data[0] % 3];
  try {
    ninety::FlatMesh mesh = ninety::read_mesh_buffer(reinterpret_cast<const char*>(data + 1), size - 1, name);
    ninety::compute_stats(mesh);
    ninety::validate_mesh(mesh, name);
  } catch (const ninety::InputError&) {
  }
  return 0;
}
