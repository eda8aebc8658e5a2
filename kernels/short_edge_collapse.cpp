// The short-edge collapse (see short_edge_collapse.h).
#include "kernels/short_edge_collapse.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "kernels/centroid_smoothing.h"
#include "kernels/steps_toward.h"
#include "mesh/degrees.h"

namespace ninety {

std::array<int32_t, 2> sliver_edge(const CornerMesh& mesh, int32_t t, double sliver_degrees) {
  if (!mesh.face_alive(t)) return {-1, -1};
  int32_t smallest = 0;
  double largest_cos = -2.0;
  for (int k = 0; k < 3; ++k) {
    const double c = corner_cosine(mesh, 3 * t + k);
    if (c > largest_cos) largest_cos = c, smallest = k;
  }
  if (!(largest_cos > std::cos(sliver_degrees * kPi / 180.0))) return {-1, -1};
  const int32_t u = mesh.V[3 * t + (smallest + 1) % 3], w = mesh.V[3 * t + (smallest + 2) % 3];
  if (mesh.is_boundary_or_pinned(u) || mesh.is_boundary_or_pinned(w)) return {-1, -1};
  return {u, w};
}

int32_t collapse_cluster(OperatorContext& ctx, const int32_t* cluster, int count) {
  CornerMesh& mesh = ctx.mesh;
  for (int i = 0; i < count; ++i)
    if (mesh.is_boundary_or_pinned(cluster[i])) return -1;
  thread_local std::vector<int32_t> faces, star;
  thread_local VoidRegion region;
  // The cluster's stars, each triangle once (for a pair: edge_star's order).
  vertex_star(mesh, cluster[0], faces);
  for (int i = 1; i < count; ++i) {
    vertex_star(mesh, cluster[i], star);
    for (int32_t t : star)
      if (std::find(faces.begin(), faces.end(), t) == faces.end()) faces.push_back(t);
  }
  // Every vertex of the cluster is inside the union of its stars; any other
  // vertex inside would go too, so the void must hold the cluster alone.
  if (!build_closed_void(mesh, faces, region) || region.interior.size() != static_cast<std::size_t>(count) ||
      !region.closed)
    return -1;
  if (refill_shrinks_small_component(mesh, region)) return -1;
  const double cos_max = ctx.bounds.cos_max;
  StarQuality before;
  for (int32_t t : region.faces)
    include_triangle(before, position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                     position(mesh, mesh.V[3 * t + 2]), cos_max);
  thread_local std::vector<Vec3> ring;
  ring.clear();
  for (int32_t r : region.ring) ring.push_back(position(mesh, r));
  const FanConstraints fan(mesh, region, ctx.bounds, AcceptMode::Strict);
  // A pair's fan faces as the removed triangles did (FanConstraints). Around
  // a tiny triangle those are needles whose normals swing with the least
  // move of a vertex (on a 120k gyroid the fold and crease tests against
  // them refused every candidate that improved the angles), so there each
  // new triangle faces within the fold bound of the input surface near it.
  auto faces_input_surface = [&](Vec3 p) {
    for (int32_t i = 0; i < region.edges(); ++i) {
      const Vec3 a = ring[static_cast<std::size_t>(i)], b = ring[static_cast<std::size_t>(region.ring_next(i))];
      const Vec3 n = cross(b - a, p - a);
      const double length = norm(n);
      const std::optional<Vec3> input = ctx.surface.normal_near((1.0 / 3.0) * (a + b + p));
      if (!(length > 0) || !input || dot(n, *input) < ctx.bounds.cos_fold * length) return false;
    }
    return true;
  };
  auto acceptable = [&](Vec3 p) {
    return star_improves_at(ring.data(), region.edges(), true, p, before, ctx.bounds) &&
           (count == 2 ? fan.keeps_orientation(p) : faces_input_surface(p));
  };
  auto commit = [&](Vec3 p) { return refill_with(ctx, region, p); };
  for (int i = 0; i < count; ++i)
    if (acceptable(position(mesh, cluster[i]))) return commit(position(mesh, cluster[i]));
  // The cluster's centre on the surface, searched within its reach (for a
  // pair: the midpoint, within half the edge).
  Vec3 sum = position(mesh, cluster[0]);
  for (int i = 1; i < count; ++i) sum = sum + position(mesh, cluster[i]);
  const Vec3 centre = (1.0 / count) * sum;
  double reach = 0.5 * norm(position(mesh, cluster[1]) - position(mesh, cluster[0]));
  if (count > 2)
    for (int i = 0; i < count; ++i) reach = std::max(reach, norm(position(mesh, cluster[i]) - centre));
  const SurfaceIndex::Closest middle = ctx.surface.closest_point(centre, reach);
  if (!std::isfinite(middle.distance)) return -1;
  const Vec3 mid = middle.point;
  if (acceptable(mid)) return commit(mid);
  const std::optional<Vec3> q = farthest_step_toward(ctx.surface, mid, fan.center(), [&](const SurfaceIndex::Closest& c) {
    return std::isfinite(c.distance) && acceptable(c.point);
  });
  return q ? commit(*q) : -1;
}

int32_t collapse_short_edge(OperatorContext& ctx, int32_t u, int32_t w) {
  const int32_t pair[2] = {u, w};
  return collapse_cluster(ctx, pair, 2);
}

int32_t collapse_tiny_triangle_on(OperatorContext& ctx, int32_t u, int32_t w, const std::array<int32_t, 3>& near) {
  CornerMesh& mesh = ctx.mesh;
  const double length = norm(position(mesh, w) - position(mesh, u));
  // The two triangles on edge (u, w): the corners of u whose next vertex is w, or the reverse.
  thread_local std::vector<int32_t> corners;
  mesh.corners_around(u, corners);
  for (int32_t c : corners) {
    const int32_t n = mesh.V[CornerMesh::next(c)], p = mesh.V[CornerMesh::prev(c)];
    if (n != w && p != w) continue;
    const int32_t x = n == w ? p : n;
    const Vec3 px = position(mesh, x);
    if (norm(px - position(mesh, u)) > kTinyTriangleRatio * length ||
        norm(px - position(mesh, w)) > kTinyTriangleRatio * length ||
        std::none_of(near.begin(), near.end(), [&](int32_t a) { return x == a || mesh.joined(a, x); }))
      continue;
    const int32_t triple[3] = {u, w, x};
    const int32_t merged = collapse_cluster(ctx, triple, 3);
    if (merged >= 0) return merged;
  }
  return -1;
}

bool collapse_slivers_beside(OperatorContext& ctx, int32_t t, double degrees) {
  CornerMesh& mesh = ctx.mesh;
  std::vector<int32_t> corners, faces;
  for (int k = 0; k < 3; ++k) {
    mesh.corners_around(mesh.V[3 * t + k], corners);
    for (int32_t c : corners) faces.push_back(CornerMesh::face_of(c));
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const int32_t a = mesh.V[3 * t], b = mesh.V[3 * t + 1], c = mesh.V[3 * t + 2];
  bool any = false;
  for (int32_t f : faces) {
    // While t lives its vertices are the same; a slot a collapse has
    // reused may hold a triangle further away, beyond the patch's reach.
    if (!mesh.face_alive(t)) break;
    bool beside = false;
    for (int k = 0; k < 3; ++k) {
      const int32_t x = mesh.V[3 * f + k];
      beside |= x == a || x == b || x == c;
    }
    if (!beside) continue;
    const std::array<int32_t, 2> edge = sliver_edge(mesh, f, degrees);
    if (edge[0] < 0) continue;
    // A short edge that cannot go alone may be a side of a tiny triangle
    // (three vertices almost on top of one another): the three go together.
    if (collapse_short_edge(ctx, edge[0], edge[1]) >= 0 ||
        collapse_tiny_triangle_on(ctx, edge[0], edge[1], {a, b, c}) >= 0)
      any = true;
  }
  return any;
}

}  // namespace ninety
