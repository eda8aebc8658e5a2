// spatially_reordered: the same mesh with its vertices in Morton (Z-order)
// order of their positions and its faces in the order of their smallest new
// vertex index, with the slot each input vertex and face went to.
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
  FlatMesh mesh;                        // the reordered mesh
  std::vector<int32_t> vertex_slot;     // input vertex i is mesh vertex vertex_slot[i]
  std::vector<int32_t> face_slot;       // input face f is mesh face face_slot[f]
};

// Deterministic: ties (vertices in the same cell, faces with the same
// smallest vertex) keep their input order. Each face keeps its corners in
// their order, so orientation is kept.
SpatialReorder spatially_reordered(const FlatMesh& input);

}  // namespace ninety
