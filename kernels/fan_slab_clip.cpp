// FanConstraints::slabs_meet (see fan_constraints.h).
//
// Most relocations and voids tried on a scan have no acceptable point at
// all: their ring is too wide or too skewed for any apex. Darts and pool
// refinement found that out only after throwing every dart of every level
// (48 at the lowest effort). The slabs are half-spaces, so whether they meet
// a triangle is decided exactly by clipping the triangle with them.
//
// Only the verdict is used, not the clipped pieces: sampling on them lands
// many more darts in acceptable places (each sample then picks the best of
// more acceptable darts), but on marching-cubes meshes that shifted the
// operators' balance (more injections, fewer ejections) and left long tails
// of survivors: 11-13 rounds became 59-100 on a 100k sphere.
#include <vector>

#include "kernels/fan_constraints.h"

namespace ninety {

namespace {

// Keeps the part of convex polygon `in` where dot(x - origin, dir) >= 0.
void clip_polygon(const std::vector<Vec3>& in, Vec3 origin, Vec3 dir, std::vector<Vec3>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p = in[i], q = in[(i + 1) % n];
    const double dp = dot(p - origin, dir), dq = dot(q - origin, dir);
    if (dp >= 0) out.push_back(p);
    // The edge crosses the plane: add the crossing point.
    if ((dp >= 0) != (dq >= 0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
  }
}

}  // namespace

void FanConstraints::clip_triangle_to_slabs(const Vec3* corner, std::vector<Vec3>& polygon) const {
  thread_local std::vector<Vec3> scratch;
  polygon.assign(corner, corner + 3);
  for (int32_t i = 0; i < m_ && polygon.size() >= 3; ++i) {
    const RingEdge& g = edges_[i];
    // Inside the slab of edge a -> b: past the plane through a, before the one through b.
    const Vec3 back = -1.0 * g.e;
    bool inside_a = true, inside_b = true;
    for (const Vec3& p : polygon) {
      inside_a = inside_a && dot(p - g.a, g.e) >= 0;
      inside_b = inside_b && dot(p - g.b, back) >= 0;
    }
    if (!inside_a) {
      clip_polygon(polygon, g.a, g.e, scratch);
      polygon.swap(scratch);
    }
    if (!inside_b && polygon.size() >= 3) {
      clip_polygon(polygon, g.b, back, scratch);
      polygon.swap(scratch);
    }
  }
  if (polygon.size() < 3) polygon.clear();
}

bool FanConstraints::slabs_meet(const SampleDomain& domain) const {
  if (domain.arity != 3) return true;
  thread_local std::vector<Vec3> polygon;
  for (std::size_t t = 0; t < domain.size(); ++t) {
    clip_triangle_to_slabs(&domain.points[3 * t], polygon);
    if (!polygon.empty()) return true;
  }
  return false;
}

}  // namespace ninety
