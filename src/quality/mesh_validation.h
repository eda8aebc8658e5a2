// validate_mesh: checks that a triangle mesh is something the engine can
// remesh -- finite coordinates, valid and distinct indices, no zero-area
// faces, manifold and consistently oriented edges, manifold vertices -- and
// throws InputError naming the first offending element otherwise.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

// A face counts as zero-area when its area is at most this times the
// squared bounding-box diagonal (or when one of its angles is exactly 0).
constexpr double kZeroAreaRelative = 1e-14;

// Faces and vertices are numbered from 1 in messages, in the order of the
// mesh (a reader's order: file order, a polygon counting as the triangles it
// was split into), and every message says so once, at its end:
//   "<source>: face 12 (vertices 3 7 9): zero area (faces and vertices
//    numbered from 1)"
//   "<source>: edge (3, 7) is shared by 3 faces (12, 40 and 41): non-manifold
//    edge (faces and vertices numbered from 1)"
//   "<source>: edge (3, 7) is used in the same direction by faces 12 and 40:
//    inconsistent orientation (faces and vertices numbered from 1)"
//   "<source>: vertex 5 joins 2 separate fans of faces (through faces 1 and
//    4): non-manifold vertex (faces and vertices numbered from 1)"
// with "N ... in all; " put before the note when the same problem occurs
// N > 1 times. Isolated vertices (in no face) are allowed. Runs in O(n) time
// plus small per-vertex sorts; fine for tens of millions of faces.
void validate_mesh(const FlatMesh& mesh, const std::string& source);

// Only the checks for what has no sensible meaning (no faces, coordinate
// arrays of different lengths, NaN or infinite coordinates, indices out of
// range), with the same messages: what the repair (mesh_repair.h) refuses.
void validate_mesh_meaning(const FlatMesh& mesh, const std::string& source,
                           const std::vector<int32_t>* face_lines = nullptr);

// Whether validate_mesh would refuse a mesh that validate_mesh_meaning
// accepts (a repeated vertex, a zero-area face, a non-manifold or
// inconsistently oriented edge, a pinched vertex): the same scans in
// parallel, without the messages.
bool mesh_has_defects(const FlatMesh& mesh);

// Faces of area at most this count as zero-area (kZeroAreaRelative times
// the squared bounding-box diagonal), and the test itself.
double zero_area_floor(const FlatMesh& mesh);
bool face_has_zero_area(const FlatMesh& mesh, std::size_t f, double area_floor);

// The same, where `face_lines` (from read_mesh, may be null) gives the source
// line of each face, 0 when unknown: messages about a face then start
// "<source>:<line>: " with the line of the face at fault (the one that makes
// an edge non-manifold or inconsistent, or starts a second fan), and name
// the lines of the other faces they list ("faces 12 and 40, on lines 15 and
// 43"). Entries past the end of a short vector count as unknown.
void validate_mesh(const FlatMesh& mesh, const std::string& source,
                   const std::vector<int32_t>* face_lines);

}  // namespace ninety
