// VoidRegion: the hole an operator cuts around a bad triangle, and the
// re-filling of it with one new vertex connected to every ring vertex.
//
// A closed void is a topological disk of removed triangles whose boundary is
// a simple cycle ring[0..k-1] (oriented as the removed triangles were) and
// whose interior vertices are removed. Re-filling creates the triangles
// (ring[i], ring[i+1], p). An open void is the fan of a mesh-boundary vertex:
// the ring is a path and p must lie on the boundary polyline.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/corner_mesh.h"
#include "mesh/slot_allocator.h"
#include "mesh/vec3.h"

namespace ninety {

struct VoidRegion {
  std::vector<int32_t> faces;     // removed triangles
  std::vector<int32_t> interior;  // removed vertices
  std::vector<int32_t> ring;      // boundary vertices in order
  std::vector<int32_t> outside;   // corner across edge ring[i]->ring[i+1], -1 on a mesh boundary
  std::vector<Vec3> inner_normal;  // unit normal of the removed triangle on that edge
  bool closed = true;

  int32_t edges() const { return static_cast<int32_t>(closed ? ring.size() : ring.size() - 1); }
  int32_t ring_next(int32_t i) const { return (i + 1 == static_cast<int32_t>(ring.size())) ? 0 : i + 1; }
};

// The triangles around v (its star).
void vertex_star(const CornerMesh& mesh, int32_t v, std::vector<int32_t>& faces);

// The ejection void of edge (u, v): both stars, each triangle once.
void edge_star(const CornerMesh& mesh, int32_t u, int32_t v, std::vector<int32_t>& faces);

// Builds a closed void from a set of triangles; false when the set is not a
// disk with a simple boundary cycle, or when re-filling would leave a vertex
// with fewer than three triangles.
bool build_closed_void(const CornerMesh& mesh, const std::vector<int32_t>& faces, VoidRegion& out);

// The closed void of an interior vertex's star: what build_closed_void
// gives for vertex_star(v), without its general searches (relocation asks
// for one per attempt).
bool build_star_void(const CornerMesh& mesh, int32_t v, VoidRegion& out);

// The open fan of a mesh-boundary vertex v; false when v is not on the boundary.
bool build_boundary_fan(const CornerMesh& mesh, int32_t v, VoidRegion& out);

// Marching cubes makes closed components of a few triangles (an octahedron
// of 8 around a lone grid corner inside the surface). Shrunk to a
// tetrahedron or a triangular bipyramid, one kept obtuse triangles that no
// operator cleared on generated gyroids. So a re-fill from one vertex that
// would leave a component fewer than this many vertices is refused where
// it can be seen within an operator's reach: where the void and its ring
// are the whole component.
constexpr std::size_t kSmallestClosedComponent = 6;
bool refill_shrinks_small_component(const CornerMesh& mesh, const VoidRegion& region);

// Replaces the void's triangles by the fan (ring[i], ring[i+1], p); returns
// the new vertex. Slots come from `slots` (the removed ones first).
int32_t refill_void(CornerMesh& mesh, const VoidRegion& region, Vec3 p, SlotAllocator& slots);

// The cosine of the angle at corner c, between the edges to the next and
// the previous corner's vertices.
inline double corner_cosine(const CornerMesh& mesh, int32_t c) {
  const Vec3 p = position(mesh, mesh.V[c]);
  const Vec3 u = position(mesh, mesh.V[CornerMesh::next(c)]) - p, w = position(mesh, mesh.V[CornerMesh::prev(c)]) - p;
  return dot(u, w) / std::sqrt(norm2(u) * norm2(w));
}
Vec3 face_normal(const CornerMesh& mesh, int32_t t);  // unit

}  // namespace ninety
