// Collects the candidate input triangles under a void (see surface_domain.h).
#include "kernels/surface_domain.h"

#include <algorithm>

namespace ninety {

void surface_domain(const SurfaceIndex& surface, Vec3 center, double radius, Vec3 mean_normal, SampleDomain& out) {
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
}

}  // namespace ninety
