// Boundary injection: a bad triangle on the boundary gets a new vertex on its
// boundary edge, sampled on the input boundary polyline between the edge's
// ends. The void is the triangle with one or two neighbours; it is re-filled
// as an open fan from the new vertex, so the boundary edge a->b becomes
// a->p->b and p, with three or more triangles, can keep every angle acute.
// (A boundary vertex with two triangles on a straight boundary can never
// have both angles below 90: this is the way out of that configuration.)
#include <algorithm>

#include "kernels/boundary_path.h"
#include "kernels/operator.h"

namespace ninety {

bool inject_on_boundary(OperatorContext& ctx, const std::vector<int32_t>& faces, int32_t a, int32_t b,
                        AcceptMode mode, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  // A seam of the repair (both ends pinned) is shared with another sheet,
  // which would not get the new vertex.
  if (mesh.is_pinned(a) && mesh.is_pinned(b)) return false;
  VoidRegion region;
  if (!build_closed_void(mesh, faces, region) || !region.interior.empty()) return false;
  const int32_t k = static_cast<int32_t>(region.ring.size());
  int32_t j = -1;
  for (int32_t i = 0; i < k; ++i)
    if (region.ring[i] == a && region.ring[region.ring_next(i)] == b && region.outside[i] < 0) j = i;
  if (j < 0) return false;
  // Open the ring at the boundary edge: b ... a.
  VoidRegion open = region;
  open.closed = false;
  open.ring.clear();
  open.outside.clear();
  open.inner_normal.clear();
  for (int32_t step = 1; step <= k; ++step) {
    const int32_t i = (j + step) % k;
    open.ring.push_back(region.ring[i]);
    if (step < k) {
      open.outside.push_back(region.outside[i]);
      open.inner_normal.push_back(region.inner_normal[i]);
    }
  }
  SampleDomain pieces;
  std::vector<int32_t> piece_segment;
  if (!boundary_path(ctx, a, b, pieces, piece_segment)) return false;
  FanConstraints fan(mesh, open, ctx.bounds, mode);
  auto score = [&](Vec3 p) { return fan.score(p); };
  SampleResult r = throw_darts(pieces, {}, ctx.sampler, rng, score, nullptr);
  ctx.darts += r.darts;
  if (!r.found) return false;
  const int32_t pv = refill_with(ctx, open, r.point);
  auto& track = ctx.boundary.segment_of_vertex;
  if (static_cast<int32_t>(track.size()) <= pv) track.resize(static_cast<std::size_t>(pv) + 1, -1);
  track[pv] = segment_under(pieces, piece_segment, r.point);
  return true;
}

bool inject_on_boundary_of(OperatorContext& ctx, int32_t t, AcceptMode mode, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  auto across = [&](int32_t corner) { return mesh.O[corner] < 0 ? -1 : CornerMesh::face_of(mesh.O[corner]); };
  for (int k = 0; k < 3; ++k) {
    const int32_t c = 3 * t + k;
    if (mesh.O[c] >= 0) continue;
    const int32_t a = mesh.V[CornerMesh::next(c)], b = mesh.V[CornerMesh::prev(c)];
    const int32_t n1 = across(CornerMesh::next(c)), n2 = across(CornerMesh::prev(c));
    std::vector<std::vector<int32_t>> sets;
    if (n1 >= 0 && n2 >= 0) sets.push_back({t, n1, n2});
    if (n1 >= 0) sets.push_back({t, n1});
    if (n2 >= 0) sets.push_back({t, n2});
    for (const auto& faces : sets)
      if (inject_on_boundary(ctx, faces, a, b, mode, rng)) return true;
  }
  return false;
}

}  // namespace ninety
