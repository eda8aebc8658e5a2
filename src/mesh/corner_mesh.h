// CornerMesh: the working triangle mesh as flat arrays and a corner table.
//
// Corner c = 3*t + k is the k-th corner of triangle t. V[c] is its vertex and
// O[c] the corner opposite it across the edge it faces (the edge from
// V[next(c)] to V[prev(c)]), or -1 where that edge is on the boundary.
// Positions are structure-of-arrays. Deleted triangles have V[3t] == -1 and
// deleted vertices have vertex_corner[v] == -1; both are reused from free
// lists, and compact() renumbers at the end. Nothing is a pointer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/edge_buckets.h"
#include "mesh/flat_mesh.h"
#include "mesh/vec3.h"

namespace ninety {

class CornerMesh {
 public:
  std::vector<double> x, y, z;
  std::vector<int32_t> V, O;
  std::vector<int32_t> vertex_corner;  // one incident corner per vertex, -1 when dead
  // Non-zero for a vertex no edit may move or remove: kPinnedByRepair (a
  // repaired non-manifold vertex or seam end, see quality/mesh_repair.h) or
  // kPinnedOnFeature (mesh/feature_edges.h); empty when none is. Slots past
  // its end are not pinned; a pinned vertex never dies, so its slot is
  // never reused.
  std::vector<uint8_t> pinned;
  static constexpr uint8_t kPinnedByRepair = 1, kPinnedOnFeature = 2;
  // The feature edges, as sorted keys (lower slot << 32 | higher slot).
  std::vector<uint64_t> kept_edges;

  // Builds the corner table. The input must be an oriented manifold with
  // boundary (see validate_mesh); unreferenced vertices stay dead slots.
  static CornerMesh from_flat(const FlatMesh& mesh);
  // The same, given bucket_edges(mesh.faces, mesh.num_vertices()).
  static CornerMesh from_flat(const FlatMesh& mesh, const EdgeBuckets& buckets);
  // The order to list live slots in: the slots named here first, in this
  // order (each at most once; dead ones skipped), then every other live slot
  // in slot order.
  struct SlotOrder {
    std::vector<int32_t> vertices, faces;
  };
  // Live triangles and referenced vertices, renumbered densely in slot order
  // (or in `order`).
  FlatMesh to_flat(const SlotOrder* order = nullptr) const;

  static int32_t next(int32_t c) { return (c % 3 == 2) ? c - 2 : c + 1; }
  static int32_t prev(int32_t c) { return (c % 3 == 0) ? c + 2 : c - 1; }
  static int32_t face_of(int32_t c) { return c / 3; }

  int32_t face_slots() const { return static_cast<int32_t>(V.size() / 3); }
  int32_t vertex_slots() const { return static_cast<int32_t>(x.size()); }
  bool face_alive(int32_t t) const { return V[3 * t] >= 0; }
  bool vertex_alive(int32_t v) const { return vertex_corner[v] >= 0; }
  bool is_pinned(int32_t v) const {
    return static_cast<std::size_t>(v) < pinned.size() && pinned[static_cast<std::size_t>(v)] != 0;
  }
  bool pinned_by_repair(int32_t v) const { return is_pinned(v) && pinned[static_cast<std::size_t>(v)] == kPinnedByRepair; }
  // The key of edge (a, b) in kept_edges: lower slot << 32 | higher slot.
  static uint64_t edge_key(int32_t a, int32_t b) {
    return (uint64_t{static_cast<uint32_t>(a < b ? a : b)} << 32) | static_cast<uint32_t>(a < b ? b : a);
  }
  // True for an edge no edit may remove: one between two vertices pinned by
  // the repair (it may be one of its seams) or a feature edge.
  bool edge_is_kept(int32_t a, int32_t b) const;
  int32_t live_faces() const { return live_faces_; }
  int32_t live_vertices() const { return live_vertices_; }

  // Around a vertex: the corner of the next triangle counter-clockwise
  // (across the edge V[c]->V[prev(c)]) or clockwise, -1 at a boundary.
  int32_t swing_ccw(int32_t c) const {
    int32_t o = O[next(c)];
    return o < 0 ? -1 : next(o);
  }
  int32_t swing_cw(int32_t c) const {
    int32_t o = O[prev(c)];
    return o < 0 ? -1 : prev(o);
  }

  // The corners at v in counter-clockwise order; for a boundary vertex the
  // first is the one whose edge to V[next(c)] is a boundary edge.
  void corners_around(int32_t v, std::vector<int32_t>& out) const;
  bool is_boundary_vertex(int32_t v) const;
  // The vertices only boundary moves may move: an interior edit (a
  // relocation, a pull, a collapse) leaves these where they are.
  bool is_boundary_or_pinned(int32_t v) const { return is_pinned(v) || is_boundary_vertex(v); }
  // Whether an edge joins u and w.
  bool joined(int32_t u, int32_t w) const;
  // The number of triangles at v, or `cap` when there are at least that many.
  int32_t valence(int32_t v, int32_t cap = INT32_MAX) const;

  // Slot management for topology edits.
  int32_t allocate_face();
  int32_t allocate_vertex();
  void free_face(int32_t t);
  void free_vertex(int32_t v);

  // Reserve capacity so that allocations in a pass do not reallocate.
  void reserve_slots(int32_t faces, int32_t vertices);

  // For parallel edits (see SlotAllocator): take `count` dead slots, from the
  // free lists first and then new ones at the end, in a fixed order.
  std::vector<int32_t> take_dead_faces(int32_t count);
  std::vector<int32_t> take_dead_vertices(int32_t count);
  // Mark a slot dead without touching the free lists or the live counts.
  void clear_face(int32_t t);
  void clear_vertex(int32_t v) { vertex_corner[v] = -1; }
  // Hand dead slots back to the free lists; settle the live counts.
  void return_dead_face(int32_t t) { free_faces_.push_back(t); }
  void return_dead_vertex(int32_t v) { free_vertices_.push_back(v); }
  void add_live(int32_t faces, int32_t vertices) {
    live_faces_ += faces;
    live_vertices_ += vertices;
  }

 private:
  std::vector<int32_t> free_faces_, free_vertices_;
  int32_t live_faces_ = 0, live_vertices_ = 0;
};

// Vertex v's position.
inline Vec3 position(const CornerMesh& mesh, int32_t v) { return {mesh.x[v], mesh.y[v], mesh.z[v]}; }
// Triangle t's normal scaled by twice its area (not normalized).
inline Vec3 area_normal(const CornerMesh& mesh, int32_t t) {
  const Vec3 a = position(mesh, mesh.V[3 * t]);
  return cross(position(mesh, mesh.V[3 * t + 1]) - a, position(mesh, mesh.V[3 * t + 2]) - a);
}

}  // namespace ninety
