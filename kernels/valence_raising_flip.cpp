// The valence-raising flip (see valence_raising_flip.h).
#include "kernels/valence_raising_flip.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernels/centroid_smoothing.h"
#include "kernels/edge_flip.h"

namespace ninety {

int32_t rigid_valence(const AngleBounds& bounds) {
  // A hair above the exact ratio, so that 360 / 90 is 4 whatever the rounding.
  return static_cast<int32_t>(std::floor(360.0 / bounds.max_angle + 1e-9));
}

bool raise_valence_by_flip(OperatorContext& ctx, int32_t v, std::array<int32_t, 4>* changed) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_vertex(v)) return false;
  thread_local std::vector<int32_t> corners;
  mesh.corners_around(v, corners);
  if (static_cast<int32_t>(corners.size()) > rigid_valence(ctx.bounds)) return false;
  thread_local VoidRegion region;
  if (!build_star_void(mesh, v, region) || region.interior.size() != 1) return false;
  const double cos_max = ctx.bounds.cos_max;
  const StarQuality star = star_quality(mesh, region, position(mesh, v), cos_max);

  // Each corner k of v faces a link edge (a, b); the endpoint that keeps
  // fewer triangles after the flip should keep as many as it can.
  struct Candidate {
    int32_t corner, least_valence;
  };
  thread_local std::vector<Candidate> order;
  order.assign(corners.size(), Candidate{});
  std::size_t count = 0;
  for (int32_t k : corners) {
    if (mesh.O[k] < 0) continue;
    const int32_t a = mesh.V[CornerMesh::next(k)], b = mesh.V[CornerMesh::prev(k)];
    order[count++] = {k, std::min(mesh.valence(a), mesh.valence(b))};
  }
  std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
                   [](const Candidate& x, const Candidate& y) { return x.least_valence > y.least_valence; });

  for (std::size_t i = 0; i < count; ++i) {
    const int32_t k = order[i].corner;
    const int32_t a = mesh.V[CornerMesh::next(k)], b = mesh.V[CornerMesh::prev(k)], d = mesh.V[mesh.O[k]];
    StarQuality before = star;
    include_triangle(before, position(mesh, d), position(mesh, b), position(mesh, a), cos_max);
    FlipRecord record;
    if (!flip_edge(mesh, k, ctx.bounds, record)) continue;
    if (build_star_void(mesh, v, region) && region.interior.size() == 1 && smooth_from(ctx, v, region, before, true)) {
      if (changed) *changed = {v, a, b, d};
      return true;
    }
    undo_flip(mesh, record);
  }
  return false;
}

}  // namespace ninety
