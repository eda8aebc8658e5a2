// Collects the candidate input triangles under a void (see surface_domain.h).
#include "kernels/surface_domain.h"

#include <algorithm>

#include "kernels/recent_answers.h"

namespace ninety {

void surface_domain(const SurfaceIndex& surface, Vec3 center, double radius, Vec3 mean_normal, SampleDomain& out) {
  // A repeat is answered by a copy of the domain made before (recent_answers.h).
  thread_local RecentAnswers<SampleDomain, 4> recent;
  const SurfaceQuestion question{surface.serial(), center, radius, mean_normal};
  if (const SampleDomain* known = recent.find(question)) {
    out.arity = known->arity;
    out.points = known->points;
    return;
  }
  thread_local std::vector<int32_t> near;  // scratch: no allocation per call
  near.clear();
  surface.triangles_near(center, radius, near);
  // Keep the triangles that can hold a sample, in place; each is decided
  // on its own, so filtering before the sort below gives the same pool.
  const double r2 = radius * radius;
  auto can_hold = [&](int32_t t) {
    // Triangles facing away (the far side of a thin part) cannot host a
    // vertex that keeps the void's orientation.
    if (dot(surface.triangle_normal(t), mean_normal) < 0.2) return false;
    const Vec3 a = surface.corner(t, 0), b = surface.corner(t, 1), c = surface.corner(t, 2);
    // A corner inside the ball decides at once (most do); else the exact test.
    if (norm2(a - center) <= r2 || norm2(b - center) <= r2 || norm2(c - center) <= r2) return true;
    return norm(closest_point_on_triangle(center, a, b, c) - center) <= radius;
  };
  near.erase(std::remove_if(near.begin(), near.end(), [&](int32_t t) { return !can_hold(t); }), near.end());
  // Embree reports in traversal order; sort so the pool is the same on every run.
  std::sort(near.begin(), near.end());
  out.arity = 3;
  out.clear();
  out.points.reserve(3 * near.size());
  for (int32_t t : near) out.points.insert(out.points.end(), {surface.corner(t, 0), surface.corner(t, 1), surface.corner(t, 2)});
  SampleDomain& kept = recent.remember(question);
  kept.arity = out.arity;
  kept.points = out.points;
}

void clip_to_cube(const SampleDomain& domain, Vec3 center, double half, SampleDomain& out) {
  out.arity = 3;
  out.clear();
  // A triangle cut by six planes has at most nine corners.
  constexpr int kMax = 12;
  Vec3 poly[kMax], next[kMax];
  for (std::size_t i = 0; i < domain.size(); ++i) {
    int n = 3;
    for (int k = 0; k < 3; ++k) poly[k] = domain.points[3 * i + static_cast<std::size_t>(k)];
    // Keep the side where sign * (p[axis] - centre[axis]) <= half.
    for (int plane = 0; plane < 6 && n > 0; ++plane) {
      const int axis = plane / 2;
      const double sign = plane % 2 == 0 ? 1.0 : -1.0;
      auto outside = [&](Vec3 p) {
        const double c[3] = {p.x - center.x, p.y - center.y, p.z - center.z};
        return sign * c[axis] - half;
      };
      int m = 0;
      for (int k = 0; k < n; ++k) {
        const Vec3 a = poly[k], b = poly[(k + 1) % n];
        const double da = outside(a), db = outside(b);
        if (da <= 0) next[m++] = a;
        if ((da <= 0) != (db <= 0)) next[m++] = a + (da / (da - db)) * (b - a);
      }
      n = m;
      for (int k = 0; k < n; ++k) poly[k] = next[k];
    }
    for (int k = 1; k + 1 < n; ++k) {
      if (!(norm2(cross(poly[k] - poly[0], poly[k + 1] - poly[0])) > 0)) continue;
      out.points.insert(out.points.end(), {poly[0], poly[k], poly[k + 1]});
    }
  }
}

}  // namespace ninety
