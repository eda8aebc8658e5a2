// validate_mesh: checks that a triangle mesh is something the engine can
// remesh -- finite coordinates, valid and distinct indices, no zero-area
// faces, manifold and consistently oriented edges, manifold vertices -- and
// throws InputError naming the first offending element otherwise.
#pragma once
#include <string>

#include "mesh/flat_mesh.h"

namespace ninety {

// A face counts as zero-area when its area is at most this times the
// squared bounding-box diagonal (or when one of its angles is exactly 0).
constexpr double kZeroAreaRelative = 1e-14;

// Messages look like
//   "<source>: face 12 (vertices 3 7 9): zero area"
//   "<source>: edge (3, 7) is shared by 3 faces (12, 40, 41): non-manifold edge"
//   "<source>: edge (3, 7) is used in the same direction by faces 12 and 40:
//    inconsistent orientation"
//   "<source>: vertex 5 joins 2 separate fans of faces: non-manifold vertex"
// with " (N ... in all)" appended when the same problem occurs N > 1 times.
// Isolated vertices (in no face) are allowed. Runs in O(n) time plus small
// per-vertex sorts; fine for tens of millions of faces.
void validate_mesh(const FlatMesh& mesh, const std::string& source);

}  // namespace ninety
