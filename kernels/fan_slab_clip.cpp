// FanConstraints::may_hold_apex (see fan_constraints.h).
//
// Most relocations and voids tried on a scan have no acceptable point at
// all: their ring is too wide or too skewed for any apex. Darts and pool
// refinement found that out only after throwing every dart of every level
// (48 at the lowest effort). Three of the conditions on the apex are convex
// per ring edge, so whether all of them meet a triangle of the domain is
// decided exactly by clipping the triangle:
//  - the slab (both base angles at most 90 degrees): two half-spaces;
//  - the fold bound (the new triangle's normal within fold_angle of the
//    removed one's): a wedge around the edge's line, two half-spaces when
//    fold_angle is below 90 degrees;
//  - and the apex angle: a piece left wholly inside one edge's diametral
//    ball (a convex set), or inside several of them together, has no
//    acceptable point either.
//
// Only the verdict is used, not the clipped pieces: sampling on them lands
// many more darts in acceptable places (each sample then picks the best of
// more acceptable darts), but on marching-cubes meshes that shifted the
// operators' balance (more injections, fewer ejections) and left long tails
// of survivors. Darts thrown about the one point the cover test finds
// outside every ball did the same on a smaller scale: faster, but more
// survivors (see docs/benchmarks.md, "Why the code is as it is", clipped
// pieces).
#include <algorithm>
#include <cmath>
#include <utility>

#include "kernels/ball_cover.h"
#include "kernels/fan_constraints.h"
#include "kernels/halfspace_program.h"
#include "mesh/degrees.h"

namespace ninety {

namespace {

// At most 3 + 4m points after clipping by the 4m planes of m ring edges;
// voids this code builds have fewer than 60 ring edges.
constexpr int kMaxPolygon = 256;

// The fold wedge is widened by this much (degrees), so rounding in its
// planes can only keep a point the exact test rejects, never the reverse.
constexpr double kWedgeSlack = 1e-6;
// Pieces smaller than this, relative to the longest ring edge squared, are
// no piece: a dart lands in one with odds of 1e-14, and rounding alone
// decides whether such a sliver survives the clipping.
constexpr double kNoArea = 1e-14;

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

bool FanConstraints::fold_wedges(std::vector<Vec3>& wedge) const {
  // From the cosine the exact test uses, so the two cannot disagree. The
  // bound changes only with the effort, so its arc cosine, sine and cosine
  // are kept for the last bound this thread asked about (a relocation asks
  // twice, for its two verdicts).
  struct Opening {
    double cos_fold = 2.0;  // none yet
    double fold = 0, s = 0, c = 0;
  };
  thread_local Opening last;
  if (last.cos_fold != bounds_.cos_fold) {
    last.cos_fold = bounds_.cos_fold;
    last.fold = std::acos(std::clamp(bounds_.cos_fold, -1.0, 1.0)) / kRadiansPerDegree + kWedgeSlack;
    last.s = std::sin(last.fold * kRadiansPerDegree);
    last.c = std::cos(last.fold * kRadiansPerDegree);
  }
  if (!(last.fold < 90.0)) return false;
  const double s = last.s, c = last.c;
  wedge.resize(2 * static_cast<std::size_t>(m_));
  for (int32_t i = 0; i < m_; ++i) {
    const RingEdge& g = edges_[i];
    wedge[2 * i] = wedge[2 * i + 1] = Vec3{};  // a zero normal clips nothing
    if (!(g.len > 0)) continue;
    const Vec3 along = (1.0 / g.len) * g.e, off_line = cross(g.inner, along);
    // inner is a unit normal of a triangle on this edge, so nearly 1 here.
    if (!(norm(off_line) > 0.5)) continue;
    const Vec3 centre = normalized(off_line), side = cross(along, centre);
    wedge[2 * i] = s * centre - c * side;
    wedge[2 * i + 1] = s * centre + c * side;
  }
  return true;
}

bool FanConstraints::may_hold_apex(const SampleDomain& domain) const {
  if (domain.arity != 3) return true;
  if (4 * m_ + 3 > kMaxPolygon) return true;  // no verdict: let the darts decide
  thread_local Polygon buffers[2];  // not on the stack: Vec3 zero-initialises
  // The fold wedge of edge a -> b: the new normal e x (p - a) is p's offset
  // from the line turned a right angle about e, so it lies within the fold
  // bound of the removed normal exactly when that offset lies within it of
  // centre = inner x e / |e|.
  thread_local std::vector<Vec3> wedge;  // two plane normals per edge, through a
  const bool use_wedges = fold_wedges(wedge);
  double ring_size2 = 0;  // the longest ring edge, squared
  for (int32_t i = 0; i < m_; ++i) ring_size2 = std::max(ring_size2, edges_[i].len2);
  int32_t last_cut = 0;  // the edge that emptied the last triangle empties most others too
  thread_local std::vector<Ball> balls;  // the ring edges' diametral balls, once a piece needs them
  balls.clear();
  auto clip = [](Polygon*& polygon, Polygon*& scratch, Vec3 origin, Vec3 dir) {
    bool inside = true;
    for (int k = 0; k < polygon->n && inside; ++k) inside = dot(polygon->p[k] - origin, dir) >= 0;
    if (inside) return;
    clip_polygon(*polygon, origin, dir, *scratch);
    std::swap(polygon, scratch);
  };
  for (std::size_t t = 0; t < domain.size(); ++t) {
    Polygon* polygon = &buffers[0];
    Polygon* scratch = &buffers[1];
    polygon->n = 3;
    for (int k = 0; k < 3; ++k) polygon->p[k] = domain.points[3 * t + k];
    // Inside the slab of edge a -> b: past the plane through a, before the one through b.
    for (int32_t step = 0; step < m_ && polygon->n >= 3; ++step) {
      const int32_t i = (last_cut + step) % m_;
      const RingEdge& g = edges_[i];
      clip(polygon, scratch, g.a, g.e);
      if (polygon->n >= 3) clip(polygon, scratch, g.b, -1.0 * g.e);
      if (polygon->n < 3) last_cut = i;
    }
    for (int32_t i = 0; use_wedges && i < m_ && polygon->n >= 3; ++i) {
      clip(polygon, scratch, edges_[i].a, wedge[2 * i]);
      if (polygon->n >= 3) clip(polygon, scratch, edges_[i].a, wedge[2 * i + 1]);
    }
    if (polygon->n < 3) continue;
    // A piece of no area (clipping left a sliver along a ring edge's line,
    // where every new triangle is degenerate) holds no point a dart could
    // be expected to hit; keeping it made the verdict hang on the last bits.
    Vec3 twice_area;
    for (int k = 1; k + 1 < polygon->n; ++k)
      twice_area = twice_area + cross(polygon->p[k] - polygon->p[0], polygon->p[k + 1] - polygon->p[0]);
    if (0.5 * norm(twice_area) <= kNoArea * ring_size2) continue;
    // Wholly inside one diametral ball: every apex angle there is above 90.
    bool in_some_ball = false;
    for (int32_t i = 0; i < m_ && !in_some_ball; ++i) {
      const RingEdge& g = edges_[i];
      bool inside = true;
      for (int k = 0; k < polygon->n && inside; ++k) inside = dot(g.a - polygon->p[k], g.b - polygon->p[k]) < 0;
      in_some_ball = inside;
    }
    if (in_some_ball) continue;
    // Or inside several together (ball_cover.h).
    if (balls.empty())
      for (int32_t i = 0; i < m_; ++i) balls.push_back({0.5 * (edges_[i].a + edges_[i].b), 0.25 * edges_[i].len2});
    const Vec3* q = &domain.points[3 * t];
    const Vec3 plane = cross(q[1] - q[0], q[2] - q[0]);
    const double plane_length = norm(plane);
    if (!(plane_length > 0) || !polygon_covered_by_balls(polygon->p, polygon->n, (1.0 / plane_length) * plane, balls))
      return true;
  }
  return false;
}

bool FanConstraints::convex_conditions_disjoint(double reach) const {
  // No verdict where may_hold_apex gives none either.
  if (4 * m_ + 3 > kMaxPolygon || !(reach > 0)) return false;
  // Each condition as dot(p - origin, dir) >= 0 with a unit dir, its plane
  // moved out by a margin: a point that passes the exact clips (up to their
  // rounding) passes these by far, so when these have no common point the
  // clips leave nothing of any domain triangle, and the verdicts agree.
  thread_local std::vector<HalfSpace> cuts;
  thread_local std::vector<Vec3> wedge;
  double ring_length = 0;
  for (int32_t i = 0; i < m_; ++i) ring_length = std::max(ring_length, edges_[i].len);
  const double coordinates = std::max({std::abs(center_.x), std::abs(center_.y), std::abs(center_.z), reach});
  const double margin = 1e-9 * ring_length + 1e-10 * coordinates;
  cuts.clear();
  auto add = [&](Vec3 origin, Vec3 dir) {
    const double length = norm(dir);
    if (!(length > 0)) return;  // a zero normal clips nothing
    const Vec3 unit = (1.0 / length) * dir;
    cuts.push_back({origin - margin * unit, unit});
  };
  for (int32_t i = 0; i < m_; ++i) {
    add(edges_[i].a, edges_[i].e);
    add(edges_[i].b, -1.0 * edges_[i].e);
  }
  if (fold_wedges(wedge))
    for (int32_t i = 0; i < m_; ++i) {
      add(edges_[i].a, wedge[2 * i]);
      add(edges_[i].a, wedge[2 * i + 1]);
    }
  // The ring's centre passing them all is the usual case for a void that
  // has an apex: nothing to prove, no program to solve.
  bool centre_passes = true;
  for (std::size_t j = 0; j < cuts.size() && centre_passes; ++j)
    centre_passes = dot(center_ - cuts[j].origin, cuts[j].dir) >= 0;
  return !centre_passes && !cube_meets_halfspaces(center_, reach, cuts);
}

}  // namespace ninety
