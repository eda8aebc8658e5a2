// spatial_order: a visiting order of faces along a Morton (Z-order) curve of
// their centroids. A color class's patches are disjoint, so the order they
// are attempted in does not change the result; visiting neighbours after
// each other keeps the mesh, the surface index and its BVH in cache, where
// the priority order (worst first) jumps across the whole mesh.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/corner_mesh.h"

namespace ninety {

// order: a permutation of 0..faces.size()-1; ties (same cell) keep their
// relative order, so the order is the same on every run.
void spatial_order(const CornerMesh& mesh, const std::vector<int32_t>& faces, std::vector<int32_t>& order);

}  // namespace ninety
