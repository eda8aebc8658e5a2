// Seidel's incremental scheme for a linear program in three dimensions (see
// halfspace_program.h), without an objective: a point inside the cube and
// every half-space so far is kept; when the next half-space excludes it,
// any point left must have one on that half-space's plane (the segment from
// it to the kept point crosses the plane inside all the earlier ones), so a
// problem one dimension down over the earlier half-spaces decides, solved
// the same way down to a line. An empty lower problem proves the whole set
// empty. Starting from the caller's centre, where most half-spaces hold,
// few of them move the point.
#include "kernels/halfspace_program.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ninety {

namespace {

// a s + b t + c >= 0 in a plane's coordinates (s, t).
struct HalfPlane {
  double a, b, c;
};

// A point (s, t) of the square |s|, |t| <= bound in planes[0, n) (each
// up to `slack`), found from (s, t) itself; false when there is none.
bool solve_in_plane(const std::vector<HalfPlane>& planes, std::size_t n, double bound, double slack, double& s,
                    double& t) {
  for (std::size_t k = 0; k < n; ++k) {
    const HalfPlane& h = planes[k];
    if (h.a * s + h.b * t + h.c >= -slack) continue;
    // Nowhere in the square: no line problem needed (this also takes a
    // half-plane of a parallel plane, a = b = 0).
    if (h.c + (std::abs(h.a) + std::abs(h.b)) * bound < -slack) return false;
    // The point moves to h's line, x = x0 + lambda w, within what the
    // square and the earlier half-planes leave of it.
    const double nn = h.a * h.a + h.b * h.b, len = std::sqrt(nn);
    // A plane parallel to this one but for underflow, held to within the
    // slack: count it as held (the answer errs towards "met").
    if (!(nn > 0)) continue;
    const double ws = -h.b / len, wt = h.a / len;
    const double x0s = -h.c * h.a / nn, x0t = -h.c * h.b / nn;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    // g lambda + f >= -slack narrows [lo, hi]; false when it leaves nothing.
    auto narrow = [&](double g, double f) {
      f += slack;
      if (g > 0)
        lo = std::max(lo, -f / g);
      else if (g < 0)
        hi = std::min(hi, -f / g);
      else if (f < 0)
        return false;
      return true;
    };
    bool ok = narrow(ws, x0s + bound) && narrow(-ws, bound - x0s) && narrow(wt, x0t + bound) &&
              narrow(-wt, bound - x0t);
    for (std::size_t i = 0; i < k && ok; ++i) {
      const HalfPlane& e = planes[i];
      ok = narrow(e.a * ws + e.b * wt, e.a * x0s + e.b * x0t + e.c);
    }
    if (!ok || lo > hi) return false;
    // The nearest such point to the old one: it stays near the centre,
    // where most half-planes already hold.
    const double lambda = std::clamp((s - x0s) * ws + (t - x0t) * wt, lo, hi);
    s = x0s + lambda * ws;
    t = x0t + lambda * wt;
  }
  return true;
}

}  // namespace

bool cube_meets_halfspaces(Vec3 centre, double half_size, const std::vector<HalfSpace>& cuts) {
  if (!(half_size >= 0)) return false;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  thread_local std::vector<HalfSpace> all;  // the cube's six faces, then the cuts
  thread_local std::vector<HalfPlane> planes;
  all.clear();
  for (const Vec3& axis : axes) {
    all.push_back({centre - half_size * axis, axis});
    all.push_back({centre + half_size * axis, -1.0 * axis});
  }
  for (const HalfSpace& h : cuts) {
    const double length = norm(h.dir);
    if (length > 0) all.push_back({h.origin, (1.0 / length) * h.dir});  // a zero normal cuts nothing
  }
  // Rounding leaves a point put on a plane a little off it, and a plane
  // given twice (a ring that runs along one edge both ways) or two planes
  // through one line would then look like an empty set: within `slack` of
  // a plane counts as inside. A constant factor of it builds up through the
  // levels; callers' margins are far larger.
  const double slack = 1e-13 * (half_size + std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)}));
  // The cube's centre passes its faces; a point that passes every half-space
  // so far is kept from there on.
  Vec3 point = centre;
  for (std::size_t j = 6; j < all.size(); ++j) {
    const HalfSpace& cut = all[j];
    if (dot(point - cut.origin, cut.dir) >= -slack) continue;
    // The plane in coordinates (s, t) about the point's foot on it; the
    // cube's part of the plane is within 2 sqrt(3) half_size of that foot.
    const Vec3 d = cut.dir;
    const Vec3 foot = point - dot(point - cut.origin, d) * d;
    const Vec3 u = normalized(cross(d, std::abs(d.x) < 0.9 ? axes[0] : axes[1]));
    const Vec3 v = cross(d, u);
    planes.resize(j);
    for (std::size_t i = 0; i < j; ++i)
      planes[i] = {dot(all[i].dir, u), dot(all[i].dir, v), dot(foot - all[i].origin, all[i].dir)};
    double s = 0, t = 0;
    if (!solve_in_plane(planes, j, 4 * half_size, slack, s, t)) return false;
    point = foot + s * u + t * v;
  }
  return true;
}

}  // namespace ninety
