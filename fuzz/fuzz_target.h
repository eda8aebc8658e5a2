// The common body of the libFuzzer targets (built with ASan + UBSan by
// fuzz/build.sh): read bytes as a mesh file, compute its statistics,
// repair it (what remesh does by default), validate it (what --strict
// does), hand it on. An InputError is the only acceptable failure;
// anything else (a crash, a sanitizer report, another exception, an abort)
// is a bug, and each one found becomes a regression test in tests/.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_repair.h"
#include "quality/mesh_stats.h"
#include "quality/mesh_validation.h"

namespace ninety::fuzz {

// Reads `size` bytes as the file `name` (its extension picks the reader) the
// way the CLI does (with face lines), then stats and validation; the mesh,
// or nothing when the input is refused.
inline std::optional<FlatMesh> read_valid_mesh(const void* data, std::size_t size, const std::string& name) {
  try {
    std::vector<int32_t> face_lines;
    FlatMesh mesh = read_mesh_buffer(static_cast<const char*>(data), size, name, &face_lines);
    compute_stats(mesh);
    try {
      repair_mesh(mesh, name, &face_lines);
    } catch (const InputError&) {
    }
    validate_mesh(mesh, name, &face_lines);
    return mesh;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace ninety::fuzz

// The whole of a reader target: the fuzzer's bytes are the file NAME.
#define NINETY_READER_FUZZ_TARGET(NAME)                                          \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) { \
    ninety::fuzz::read_valid_mesh(data, size, NAME);                             \
    return 0;                                                                    \
  }
