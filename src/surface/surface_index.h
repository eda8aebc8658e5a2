// SurfaceIndex: the input surface, kept untouched beside the working mesh, with
// an Embree BVH over its triangles (and one over its boundary segments) for
// ball queries and closest points. New vertices are sampled on these triangles
// (or, for boundary vertices, these segments), so every output vertex lies on
// the input surface.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mesh/edge_buckets.h"
#include "mesh/flat_mesh.h"
#include "mesh/vec3.h"

namespace ninety {

class SurfaceIndex {
 public:
  explicit SurfaceIndex(const FlatMesh& input);
  // The triangles only, for a caller that has the input's edge buckets
  // coming (CornerMesh::from_flat needs them too): it must then call
  // index_boundary once, before any query. The triangle BVH is built
  // meanwhile, instead of after the buckets.
  struct BoundaryLater {};
  SurfaceIndex(const FlatMesh& input, BoundaryLater);
  // The boundary segments (edges used once) and their BVH, from the edge
  // buckets of the input's faces (mesh/edge_buckets.h).
  void index_boundary(const std::vector<int32_t>& faces, const EdgeBuckets& buckets);
  ~SurfaceIndex();
  SurfaceIndex(const SurfaceIndex&) = delete;
  SurfaceIndex& operator=(const SurfaceIndex&) = delete;

  // Input triangles whose bounding box overlaps the ball; appended to out.
  void triangles_near(Vec3 center, double radius, std::vector<int32_t>& out) const;
  // Input boundary segments (indices into boundary_segments()) near the ball.
  void segments_near(Vec3 center, double radius, std::vector<int32_t>& out) const;

  struct Closest {
    Vec3 point;
    int32_t triangle = -1;
    double distance = 0;
  };
  // The closest point of the input surface to p (exact, double precision).
  Closest closest_point(Vec3 p) const;
  // The same, when some point of the surface is known to lie within
  // `within` of p (a mesh vertex, say): the search starts from that ball
  // instead of the whole surface. The same result as closest_point(p).
  Closest closest_point(Vec3 p, double within) const;
  // The normal of the input triangle closest to p (none on an empty surface).
  std::optional<Vec3> normal_near(Vec3 p) const;
  // Distance from p to the input boundary polyline (infinity without boundary).
  double distance_to_boundary(Vec3 p) const;

  Vec3 vertex(int32_t v) const {
    const double* p = &xyz_[3 * static_cast<std::size_t>(v)];
    return {p[0], p[1], p[2]};
  }
  Vec3 corner(int32_t t, int k) const { return vertex(triangles_[t].corner[k]); }
  // Unit normal, kept in single precision: it only steers which input
  // triangles a sample may land on, never where the sample is.
  Vec3 triangle_normal(int32_t t) const {
    const float* n = triangles_[t].normal;
    return {n[0], n[1], n[2]};
  }
  // Boundary edges of the input as vertex pairs, oriented as in their face.
  const std::vector<int32_t>& boundary_segments() const { return boundary_segments_; }
  double bbox_diagonal() const { return bbox_diagonal_; }
  // Unique to this index in the process (never reused, unlike its address):
  // the key under which caches of query results keep them.
  uint64_t serial() const { return serial_; }

 private:
  struct Embree;
  // Queries touch a few triangles anywhere in a big input, so what one
  // triangle needs is kept together: its corners and normal in one record
  // (also Embree's index buffer, by stride), each vertex's x, y, z side by
  // side. Separate arrays cost a cache miss each per triangle.
  struct Triangle {
    int32_t corner[3];
    float normal[3];
  };
  std::vector<Triangle> triangles_;
  std::vector<double> xyz_;                 // 3 per input vertex
  std::vector<int32_t> boundary_segments_;  // 2 per segment
  double bbox_diagonal_ = 0;
  uint64_t serial_ = 0;
  std::unique_ptr<Embree> embree_;
};

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection).
Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);
Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b);

}  // namespace ninety
