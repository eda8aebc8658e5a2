// write_mesh: saves a triangle mesh as .obj or .off (ascii, digits that read
// back to the same doubles), .ply (binary little endian, double coordinates,
// int32 indices) or .stl (binary little endian; coordinates ROUNDED to
// float32, as the format has them, and faces written as separate triangles
// with their normals: reading it back welds them again, but two vertices
// whose positions round to the same floats become one, and coordinates
// beyond float range become infinite), chosen by the extension. The file
// appears atomically: a reader sees either the old file or the complete new
// one, never a torn write.
#pragma once
#include <string>

#include "mesh/flat_mesh.h"

namespace ninety {

// Writes to "<path>.tmp.<pid>" in the same directory, fsyncs, then renames it
// over `path`. On any failure the temporary is removed and InputError is
// thrown ("<path>: cannot write: ..."); an unknown extension throws before
// anything is created. Throws std::invalid_argument if a face refers to a
// vertex the mesh does not have (a bug in the caller, not in user input).
void write_mesh(const std::string& path, const FlatMesh& mesh);

// Throws InputError when `output` names the same file as `input` (through
// any spelling: relative paths, symlinks, hard links), so that a command
// never replaces its own input. Does nothing when either does not exist.
void check_output_differs_from_input(const std::string& input, const std::string& output);

}  // namespace ninety
