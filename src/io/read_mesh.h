// read_mesh: loads a triangle mesh from an .obj, .ply or .off file (chosen by
// the extension, case-insensitively), triangulating polygons on the way.
#pragma once
#include <string>

#include "mesh/flat_mesh.h"

namespace ninety {

// Throws InputError "<path>:<line>: <what is wrong>" (or "<path>: <element>
// <index>: ..." for binary PLY) for a missing file, an unknown extension, a
// malformed or truncated file, a bad index, a NaN coordinate, a degenerate
// polygon, or a file with no faces.
FlatMesh read_mesh(const std::string& path);

// The same, from bytes already in memory; `path` picks the format and names
// the source in error messages.
FlatMesh read_mesh_buffer(const char* data, std::size_t size, const std::string& path);

}  // namespace ninety
