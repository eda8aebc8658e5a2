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
#include <utility>

#include "kernels/fan_constraints.h"

namespace ninety {

namespace {

// At most 3 + 2m points after clipping by the 2m planes of m ring edges;
// voids this code builds have fewer than 60 ring edges.
constexpr int kMaxPolygon = 128;

struct Polygon {
  Vec3 p[kMaxPolygon];
  int n = 0;
};

// Keeps the part of convex polygon `in` where dot(x - origin, dir) >= 0.
void clip_polygon(const Polygon& in, Vec3 origin, Vec3 dir, Polygon& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Vec3 p = in.p[i], q = in.p[i + 1 == in.n ? 0 : i + 1];
    const double dp = dot(p - origin, dir), dq = dot(q - origin, dir);
    if (dp >= 0) out.p[out.n++] = p;
    // The edge crosses the plane: add the crossing point.
    if ((dp >= 0) != (dq >= 0)) out.p[out.n++] = p + (dp / (dp - dq)) * (q - p);
  }
}

}  // namespace

bool FanConstraints::slabs_meet(const SampleDomain& domain) const {
  if (domain.arity != 3) return true;
  if (2 * m_ + 3 > kMaxPolygon) return true;  // no verdict: let the darts decide
  thread_local Polygon buffers[2];  // not on the stack: Vec3 zero-initialises
  int32_t last_cut = 0;  // the edge that emptied the last triangle empties most others too
  for (std::size_t t = 0; t < domain.size(); ++t) {
    Polygon* polygon = &buffers[0];
    Polygon* scratch = &buffers[1];
    polygon->n = 3;
    for (int k = 0; k < 3; ++k) polygon->p[k] = domain.points[3 * t + k];
    for (int32_t step = 0; step < m_ && polygon->n >= 3; ++step) {
      const int32_t i = (last_cut + step) % m_;
      const RingEdge& g = edges_[i];
      // Inside the slab of edge a -> b: past the plane through a, before the one through b.
      const Vec3 back = -1.0 * g.e;
      bool inside_a = true, inside_b = true;
      for (int k = 0; k < polygon->n; ++k) {
        inside_a = inside_a && dot(polygon->p[k] - g.a, g.e) >= 0;
        inside_b = inside_b && dot(polygon->p[k] - g.b, back) >= 0;
      }
      if (!inside_a) {
        clip_polygon(*polygon, g.a, g.e, *scratch);
        std::swap(polygon, scratch);
      }
      if (!inside_b && polygon->n >= 3) {
        clip_polygon(*polygon, g.b, back, *scratch);
        std::swap(polygon, scratch);
      }
      if (polygon->n < 3) last_cut = i;
    }
    if (polygon->n >= 3) return true;
  }
  return false;
}

}  // namespace ninety
