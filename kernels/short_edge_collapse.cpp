// The short-edge collapse (see short_edge_collapse.h).
#include "kernels/short_edge_collapse.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernels/centroid_smoothing.h"
#include "kernels/steps_toward.h"

namespace ninety {

std::array<int32_t, 2> sliver_edge(const CornerMesh& mesh, int32_t t, double sliver_degrees) {
  if (!mesh.face_alive(t)) return {-1, -1};
  int32_t smallest = 0;
  double largest_cos = -2.0;
  for (int k = 0; k < 3; ++k) {
    const double c = corner_cosine(mesh, 3 * t + k);
    if (c > largest_cos) largest_cos = c, smallest = k;
  }
  if (!(largest_cos > std::cos(sliver_degrees * 3.14159265358979323846 / 180.0))) return {-1, -1};
  const int32_t u = mesh.V[3 * t + (smallest + 1) % 3], w = mesh.V[3 * t + (smallest + 2) % 3];
  if (mesh.is_boundary_vertex(u) || mesh.is_boundary_vertex(w)) return {-1, -1};
  return {u, w};
}

int32_t collapse_short_edge(OperatorContext& ctx, int32_t u, int32_t w) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_vertex(u) || mesh.is_boundary_vertex(w)) return -1;
  thread_local std::vector<int32_t> faces;
  thread_local VoidRegion region;
  edge_star(mesh, u, w, faces);
  if (!build_closed_void(mesh, faces, region) || region.interior.size() != 2 || !region.closed) return -1;
  const double cos_max = ctx.bounds.cos_max;
  StarQuality before;
  for (int32_t t : region.faces)
    include_triangle(before, position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                     position(mesh, mesh.V[3 * t + 2]), cos_max);
  thread_local std::vector<Vec3> ring;
  ring.clear();
  for (int32_t r : region.ring) ring.push_back(position(mesh, r));
  const FanConstraints fan(mesh, region, ctx.bounds, AcceptMode::Strict);
  auto acceptable = [&](Vec3 p) {
    return star_improves_at(ring.data(), region.edges(), true, p, before, ctx.bounds) && fan.keeps_orientation(p);
  };
  const Vec3 pu = position(mesh, u), pw = position(mesh, w);
  const double half = 0.5 * norm(pw - pu);
  auto commit = [&](Vec3 p) { return refill_with(ctx, region, p); };
  if (acceptable(pu)) return commit(pu);
  if (acceptable(pw)) return commit(pw);
  const SurfaceIndex::Closest middle = ctx.surface.closest_point(0.5 * (pu + pw), half);
  if (!std::isfinite(middle.distance)) return -1;
  const Vec3 mid = middle.point;
  if (acceptable(mid)) return commit(mid);
  const std::optional<Vec3> q = farthest_step_toward(ctx.surface, mid, fan.center(), [&](const SurfaceIndex::Closest& c) {
    return std::isfinite(c.distance) && acceptable(c.point);
  });
  return q ? commit(*q) : -1;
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
    if (edge[0] >= 0 && collapse_short_edge(ctx, edge[0], edge[1]) >= 0) any = true;
  }
  return any;
}

}  // namespace ninety
