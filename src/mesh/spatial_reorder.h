// spatially_reorder: puts a mesh's vertices in Morton (Z-order) order of
// their positions and its faces in the order of their smallest new vertex
// index, in place, and returns the slot each vertex and face went to.
//
// The engine works on a million-triangle mesh by walking neighbourhoods:
// stars, rings, the candidate triangles under a void. Where the input lists
// its vertices in an order unrelated to space (a subdivided mesh lists the
// coarse vertices first), every step of such a walk is a cache miss; in
// Morton order neighbours mostly share cache lines. The permutations let the
// result be written back in the input's order (CornerMesh::to_flat with a
// SlotOrder), so the reordering is invisible outside the engine.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/flat_mesh.h"

namespace ninety {

struct SpatialReorder {
  std::vector<int32_t> vertex_slot;  // vertex i went to slot vertex_slot[i]
  std::vector<int32_t> face_slot;    // face f went to slot face_slot[f]
};

// Deterministic: ties (vertices in the same cell, faces with the same
// smallest vertex) keep their order. Each face keeps its corners in their
// order, so orientation is kept. In place, so that a huge mesh is not held
// twice: beside the mesh, at most one array of its size at a time.
SpatialReorder spatially_reorder(FlatMesh& mesh);

}  // namespace ninety
