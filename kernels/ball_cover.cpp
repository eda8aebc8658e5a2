// Whether a planar convex polygon lies in a union of balls (see ball_cover.h).
#include "kernels/ball_cover.h"

#include <algorithm>
#include <cmath>

namespace ninety {

namespace {

// The candidates are taken on circles shrunk by kCandidate (relative to
// their radius) and tried against disks shrunk by kCover, more: a candidate
// computed on a circle, up to rounding, never counts as covered by that
// circle's own disk, and a point of the polygon outside every (full) ball
// is outside every candidate circle, so rounding can only make the answer
// false, never wrongly true.
constexpr double kCandidate = 1e-9, kCover = 4e-9;
// Points this far outside the polygon (relative to its size) still count
// as in it: a crossing of two circles on an edge is kept whatever rounding
// does to it.
constexpr double kInside = 1e-9;

struct Disk {
  Vec3 center;           // in the polygon's plane
  double radius = 0;     // of the candidate circle
  double covers2 = 0;    // squared radius of the cover test
};

}  // namespace

bool polygon_covered_by_balls(const Vec3* poly, int n, Vec3 normal, const std::vector<Ball>& balls) {
  if (n < 3) return false;
  thread_local std::vector<Disk> disks;  // scratch: no allocation per call
  disks.clear();
  for (const Ball& b : balls) {
    // The ball's slice: a disk about the centre's foot in the plane.
    const double d = dot(b.center - poly[0], normal);
    const double r2 = b.radius2 - d * d;
    if (!(r2 > 0)) continue;
    const double r = std::sqrt(r2);
    disks.push_back({b.center - d * normal, r * (1 - kCandidate), (r * (1 - kCover)) * (r * (1 - kCover))});
  }
  if (disks.empty()) return false;
  auto covered = [&](Vec3 p) {
    for (const Disk& k : disks)
      if (norm2(p - k.center) < k.covers2) return true;
    return false;
  };
  // The polygon's corners first: a void with room for an apex usually has
  // one of them outside every ball.
  for (int k = 0; k < n; ++k)
    if (!covered(poly[k])) return false;
  // Where the circles cross the edges.
  for (int k = 0; k < n; ++k) {
    const Vec3 s = poly[k], f = poly[k + 1 == n ? 0 : k + 1] - s;
    const double a = norm2(f);
    if (!(a > 0)) continue;
    for (const Disk& c : disks) {
      const Vec3 g = s - c.center;
      const double b = dot(f, g), disc = b * b - a * (norm2(g) - c.radius * c.radius);
      if (disc < 0) continue;
      const double root = std::sqrt(disc);
      for (double t : {(-b - root) / a, (-b + root) / a})
        if (t >= 0 && t <= 1 && !covered(s + t * f)) return false;
    }
  }
  // Where two circles cross, inside the polygon.
  double size = 0;
  for (int k = 1; k < n; ++k) size = std::max(size, norm(poly[k] - poly[0]));
  auto inside = [&](Vec3 p) {
    for (int k = 0; k < n; ++k) {
      const Vec3 e = poly[k + 1 == n ? 0 : k + 1] - poly[k];
      if (dot(cross(e, p - poly[k]), normal) < -kInside * size * norm(e)) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < disks.size(); ++i)
    for (std::size_t j = i + 1; j < disks.size(); ++j) {
      const Vec3 delta = disks[j].center - disks[i].center;
      const double d = norm(delta), ri = disks[i].radius, rj = disks[j].radius;
      if (!(d > 0) || d > ri + rj || d < std::abs(ri - rj)) continue;
      const Vec3 along = (1.0 / d) * delta, across = cross(normal, along);
      const double a = (ri * ri - rj * rj + d * d) / (2 * d);
      const double h = std::sqrt(std::max(0.0, ri * ri - a * a));
      const Vec3 base = disks[i].center + a * along;
      for (const Vec3 p : {base + h * across, base - h * across})
        if (inside(p) && !covered(p)) return false;
    }
  return true;
}

}  // namespace ninety
