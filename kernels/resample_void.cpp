// Ejection and injection: cut a closed void around the bad triangle and fill
// it with one sampled vertex. Ejection removes two adjacent vertices (the
// mesh loses one); injection removes only edges (the mesh gains one).
#include <algorithm>

#include "kernels/operator.h"
#include "kernels/surface_domain.h"

namespace ninety {

int32_t refill_with(OperatorContext& ctx, const VoidRegion& region, Vec3 p) {
  if (ctx.slots) return refill_void(ctx.mesh, region, p, *ctx.slots);
  SlotAllocator serial(ctx.mesh);
  return refill_void(ctx.mesh, region, p, serial);
}

bool resample_closed_void(OperatorContext& ctx, const VoidRegion& region, AcceptMode mode, RandomStream& rng) {
  FanConstraints fan(ctx.mesh, region, ctx.bounds, mode);
  if (mode == AcceptMode::Improving && fan.old_obtuse() == 0) return false;
  // No point anywhere can be the new apex (told by the ring alone, as in
  // relocate_vertex), or none under the void: hopeless, no dart needed.
  const bool can_rule_out = fan.can_rule_out();
  if (can_rule_out && fan.convex_conditions_disjoint(ctx.surface.bbox_diagonal() + fan.radius())) return false;
  // Scratch kept per thread (a resample never runs inside another one).
  thread_local SampleDomain domain;
  surface_domain(ctx.surface, fan.center(), fan.radius(), fan.mean_normal(), domain);
  if (can_rule_out && !fan.may_hold_apex(domain)) return false;
  // The ring lies on the surface, within fan.radius() of its centre.
  std::vector<Vec3> seeds{ctx.surface.closest_point(fan.center(), fan.radius()).point};
  auto score = [&](Vec3 p) { return fan.score(p); };
  SampleResult r = throw_darts(domain, seeds, ctx.sampler, rng, score, fan.pruner());
  ctx.darts += r.darts;
  if (!r.found) return false;
  const int32_t pv = refill_with(ctx, region, r.point);
  auto& track = ctx.boundary.segment_of_vertex;
  if (!track.empty()) {
    if (static_cast<int32_t>(track.size()) <= pv) track.resize(static_cast<std::size_t>(pv) + 1, -1);
    track[pv] = -1;
  }
  return true;
}

bool eject_edge(OperatorContext& ctx, int32_t u, int32_t v, AcceptMode mode, RandomStream& rng) {
  const CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_or_pinned(u) || mesh.is_boundary_or_pinned(v)) return false;
  thread_local std::vector<int32_t> faces;  // scratch
  thread_local VoidRegion region;
  edge_star(mesh, u, v, faces);
  if (!build_closed_void(mesh, faces, region) || region.interior.size() != 2 ||
      refill_shrinks_small_component(mesh, region))
    return false;
  return resample_closed_void(ctx, region, mode, rng);
}

bool inject_into(OperatorContext& ctx, const std::vector<int32_t>& faces, AcceptMode mode, RandomStream& rng) {
  thread_local VoidRegion region;  // scratch
  if (!build_closed_void(ctx.mesh, faces, region) || !region.interior.empty()) return false;
  return resample_closed_void(ctx, region, mode, rng);
}

}  // namespace ninety
