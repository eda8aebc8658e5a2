// check_corner_mesh: verifies the corner table's own invariants -- opposite
// corners are mutual and face the same edge reversed (an oriented
// 2-manifold), every live vertex's corner points back at it, every vertex's
// triangles form one fan, no triangle repeats a vertex -- and returns a
// message naming the first broken element, or "" when all hold.
#pragma once
#include <string>

#include "mesh/corner_mesh.h"

namespace ninety {

std::string check_corner_mesh(const CornerMesh& mesh);

}  // namespace ninety
