// read_mesh: loads a triangle mesh from an .obj, .ply, .off or .stl file
// (chosen by the extension, case-insensitively), triangulating polygons on
// the way. PLY may be ascii or binary (either byte order), OFF ascii or
// Geomview's "OFF BINARY", STL binary or ascii (told apart by the file's
// size, not by its "solid" header); STL corners are welded into shared
// vertices by exact position, numbered in order of first appearance.
// Faces that repeat a vertex are passed on, not refused (see
// triangulate_polygon.h): validation reports them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

// Throws InputError "<path>:<line>: <what is wrong>" (or "<path>: <element>
// <index>: ..." for binary PLY and OFF, "<path>: facet <index>: ..." for
// binary STL, indices from 0) for a missing file, an unknown extension, a
// malformed or truncated file, a bad index, a NaN coordinate, a face of
// fewer than 3 vertices, or a file with no faces.
FlatMesh read_mesh(const std::string& path);

// The same, also filling `face_lines` (when not null) with one entry per
// triangle of the result: the 1-based line of the file face it came from
// (all triangles of a split polygon share their polygon's line; an ascii STL
// facet's is its "facet" line), or 0 when lines mean nothing (binary files). Hand it to validate_mesh so its messages
// can say "<path>:<line>: face ...".
FlatMesh read_mesh(const std::string& path, std::vector<int32_t>* face_lines);

// The same, from bytes already in memory; `path` picks the format and names
// the source in error messages.
FlatMesh read_mesh_buffer(const char* data, std::size_t size, const std::string& path);
FlatMesh read_mesh_buffer(const char* data, std::size_t size, const std::string& path,
                          std::vector<int32_t>* face_lines);

}  // namespace ninety
