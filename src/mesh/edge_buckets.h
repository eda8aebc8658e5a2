// EdgeBuckets: the corners of a triangle list grouped by the edge each one
// faces (V[next(c)] -> V[prev(c)]), so that the two uses of an inner edge
// sit side by side and a boundary edge stands alone.
//
// A counting sort by the edge's smaller end, then, inside each (small)
// bucket, by the other end and by corner: linear time, and the order one
// global sort of (edge, corner) would give. The corner table pairs the
// uses (CornerMesh::from_flat); the surface index keeps the lone ones
// (its boundary segments).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ninety {

struct EdgeBuckets {
  std::vector<int32_t> first;   // bucket v is edges[first[v] .. first[v + 1])
  std::vector<uint64_t> edges;  // (other end << 32) | corner, sorted as above
  static int32_t corner(uint64_t edge) { return static_cast<int32_t>(edge & 0xffffffffu); }
  static int32_t other_end(uint64_t edge) { return static_cast<int32_t>(edge >> 32); }
  // The ends of the edge corner c faces, as in its face.
  static int32_t from(const std::vector<int32_t>& V, int32_t c) { return V[c % 3 == 2 ? c - 2 : c + 1]; }
  static int32_t to(const std::vector<int32_t>& V, int32_t c) { return V[c % 3 == 0 ? c + 2 : c - 1]; }
};

// V: three vertex indices per triangle, each below n_vertices.
EdgeBuckets bucket_edges(const std::vector<int32_t>& V, std::size_t n_vertices);

}  // namespace ninety
