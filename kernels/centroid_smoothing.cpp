// The centroid smoothing move (see centroid_smoothing.h).
#include "kernels/centroid_smoothing.h"

#include <algorithm>
#include <cmath>

#include "kernels/steps_toward.h"

namespace ninety {

namespace {

// The cosines of triangle (a, b, c)'s largest angle (low) and smallest
// angle (high). A side of no length makes its cosines NaN, which min and
// max pass over; such a point is refused by the orientation test (a
// triangle of no area has no normal).
void cosine_extremes(Vec3 a, Vec3 b, Vec3 c, double& low, double& high) {
  const Vec3 corner[3] = {a, b, c};
  low = 1.0;
  high = -1.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = corner[(k + 1) % 3] - corner[k], w = corner[(k + 2) % 3] - corner[k];
    const double cosine = dot(u, w) / std::sqrt(norm2(u) * norm2(w));
    low = std::min(low, cosine);
    high = std::max(high, cosine);
  }
}

}  // namespace

void include_triangle(StarQuality& q, Vec3 a, Vec3 b, Vec3 c, double cos_max) {
  double low, high;
  cosine_extremes(a, b, c, low, high);
  q.obtuse += low < cos_max;
  q.largest_cos = std::min(q.largest_cos, low);
  q.smallest_cos = std::max(q.smallest_cos, high);
}

StarQuality star_quality(const CornerMesh& mesh, const VoidRegion& region, Vec3 p, double cos_max) {
  StarQuality q;
  const int32_t m = region.edges();
  for (int32_t i = 0; i < m; ++i)
    include_triangle(q, position(mesh, region.ring[i]), position(mesh, region.ring[region.ring_next(i)]), p, cos_max);
  return q;
}

bool star_improves(const StarQuality& before, const StarQuality& after, double cos_max) {
  const bool no_worse = after.obtuse <= before.obtuse && after.largest_cos >= std::min(before.largest_cos, cos_max) &&
                        after.smallest_cos <= before.smallest_cos;
  const bool better = after.obtuse < before.obtuse || after.largest_cos > before.largest_cos ||
                      after.smallest_cos < before.smallest_cos;
  return no_worse && better;
}

// An early exit at the first triangle that makes the star worse: most
// candidate positions fail, and most fail at one of the first triangles.
bool star_improves_at(const Vec3* ring, int32_t m, bool closed, Vec3 p, const StarQuality& before, const AngleBounds& bounds) {
  StarQuality after;
  const double worst_allowed = std::min(before.largest_cos, bounds.cos_max);
  const double floor_cos = std::min(before.smallest_cos, bounds.cos_min);
  for (int32_t i = 0; i < m; ++i) {
    double low, high;
    cosine_extremes(ring[i], ring[closed && i + 1 == m ? 0 : i + 1], p, low, high);
    if (!(low >= worst_allowed) || !(high <= floor_cos)) return false;
    after.obtuse += low < bounds.cos_max;
    if (after.obtuse > before.obtuse) return false;
    after.largest_cos = std::min(after.largest_cos, low);
    after.smallest_cos = std::max(after.smallest_cos, high);
  }
  return star_improves(before, after, bounds.cos_max);
}

namespace {

// The centroid of the star's triangles (ring[i], ring[i+1], p) weighted by
// their areas: the target of tangential smoothing in isotropic remeshing.
// A star of no area gives NaN, and no candidate on that line passes.
Vec3 star_area_centroid(const Vec3* ring, int32_t m, Vec3 p) {
  Vec3 sum;
  double total = 0;
  for (int32_t i = 0; i < m; ++i) {
    const Vec3 a = ring[i], b = ring[i + 1 == m ? 0 : i + 1];
    const double area = norm(cross(b - a, p - a));
    sum = sum + (area / 3.0) * (a + b + p);
    total += area;
  }
  return (1.0 / total) * sum;
}

// True when v's last attempt failed and nothing it reads has moved since.
bool would_fail_again(const CornerMesh& mesh, int32_t v, const VoidRegion& region, const SmoothingStamps& stamps) {
  const int32_t tried = stamps.tried_at[v];
  if (tried < 0 || stamps.moved_at[v] >= tried) return false;
  for (int32_t w : region.ring)
    if (stamps.moved_at[w] >= tried) return false;
  for (int32_t o : region.outside)
    if (o >= 0 && stamps.moved_at[mesh.V[o]] >= tried) return false;
  return true;
}

}  // namespace

bool smooth_toward_centroid(OperatorContext& ctx, int32_t v, SmoothingStamps* stamps) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_or_pinned(v)) return false;
  thread_local VoidRegion region;  // scratch: a move is a microsecond or two
  if (!build_star_void(mesh, v, region) || region.interior.size() != 1) return false;
  if (stamps) {
    if (would_fail_again(mesh, v, region, *stamps)) return false;
    stamps->tried_at[v] = stamps->now;
  }
  const StarQuality before = star_quality(mesh, region, position(mesh, v), ctx.bounds.cos_max);
  if (!smooth_from(ctx, v, region, before, false)) return false;
  if (stamps) stamps->moved_at[v] = stamps->now;
  return true;
}

bool smooth_from(OperatorContext& ctx, int32_t v, const VoidRegion& region, const StarQuality& before, bool may_stay) {
  CornerMesh& mesh = ctx.mesh;
  const Vec3 here = position(mesh, v);
  thread_local std::vector<Vec3> ring;
  ring.clear();
  for (int32_t w : region.ring) ring.push_back(position(mesh, w));
  // Strict mode only to skip what the relaxed modes measure of the old
  // star: the move asks the fan for its centre and orientation tests alone.
  const FanConstraints fan(mesh, region, ctx.bounds, AcceptMode::Strict);
  if (may_stay && star_improves_at(ring.data(), region.edges(), region.closed, here, before, ctx.bounds) &&
      fan.keeps_orientation(here))
    return true;
  // Better, no worse, above the angle floor (with its margin), and facing right.
  auto acceptable = [&](const SurfaceIndex::Closest& c) {
    return std::isfinite(c.distance) &&
           star_improves_at(ring.data(), region.edges(), region.closed, c.point, before, ctx.bounds) &&
           fan.keeps_orientation(c.point);
  };
  for (const Vec3 target : {fan.center(), star_area_centroid(ring.data(), region.edges(), here)}) {
    if (const std::optional<Vec3> q = farthest_step_toward(ctx.surface, here, target, acceptable)) {
      mesh.x[v] = q->x;
      mesh.y[v] = q->y;
      mesh.z[v] = q->z;
      return true;
    }
  }
  return false;
}

}  // namespace ninety
