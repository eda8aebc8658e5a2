// Ear clipping of one polygon in its best-fit (Newell) plane.
#include "io/triangulate_polygon.h"

#include <algorithm>
#include <cmath>

namespace ninety {
namespace {

struct P2 {
  double u, v;
};

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// The smallest corner angle of a candidate ear: among the ears available we
// cut the best-shaped one, so quads split along the better diagonal.
double smallest_angle(const P2& a, const P2& b, const P2& c) {
  auto angle = [](const P2& o, const P2& p, const P2& q) {
    const double ux = p.u - o.u, uy = p.v - o.v, vx = q.u - o.u, vy = q.v - o.v;
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

void append_fan(const int32_t* corners, const std::size_t* order, std::size_t count,
                std::vector<int32_t>& triangles) {
  for (std::size_t i = 1; i + 1 < count; ++i) {
    triangles.push_back(corners[order[0]]);
    triangles.push_back(corners[order[i]]);
    triangles.push_back(corners[order[i + 1]]);
  }
}

// Above this size we take the first ear instead of the best one, so that a
// huge polygon (a 10k-gon cap) costs O(n^2) rather than O(n^3).
constexpr std::size_t kBestEarLimit = 32;

}  // namespace

void triangulate_polygon(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const int32_t* corners, std::size_t count,
                         std::vector<int32_t>& triangles) {
  if (count == 3) {  // as it is, even with a repeated vertex: validation counts those
    triangles.insert(triangles.end(), corners, corners + 3);
    return;
  }
  // A corner equal to the one before it (cyclically) adds nothing to the
  // polygon's outline: drop it. A polygon with fewer than 3 distinct corners
  // becomes one triangle that repeats a vertex, so that the defect reaches
  // validation (and the repair that counts it) rather than vanishing here.
  const int32_t first = corners[0];
  std::size_t second = 1;
  while (second < count && corners[second] == first) ++second;
  std::size_t third = second + 1;
  while (third < count && (corners[third] == first || corners[third] == corners[second])) ++third;
  if (third >= count) {  // a b b (or a a a)
    const int32_t other = second < count ? corners[second] : first;
    triangles.push_back(first);
    triangles.push_back(other);
    triangles.push_back(other);
    return;
  }
  bool repeats = false;
  for (std::size_t i = 0; i < count && !repeats; ++i) repeats = corners[i] == corners[(i + 1) % count];
  if (repeats) {
    thread_local std::vector<int32_t> kept;
    kept.clear();
    for (std::size_t i = 0; i < count; ++i)
      if (corners[i] != corners[(i + 1) % count]) kept.push_back(corners[i]);
    // `kept` has 3 or more corners (as many distinct ones as `corners`) and
    // no repeats left, so the call below never comes back here.
    triangulate_polygon(x, y, z, kept.data(), kept.size(), triangles);
    return;
  }

  // Scratch space reused across calls: files with millions of quads would
  // otherwise spend their time in the allocator.
  thread_local std::vector<P2> flat;
  thread_local std::vector<std::size_t> ring;
  ring.resize(count);
  for (std::size_t i = 0; i < count; ++i) ring[i] = i;

  // Newell's normal: the area-weighted normal, well defined for non-planar
  // and non-convex polygons; its direction follows the polygon's winding.
  double nx = 0, ny = 0, nz = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t a = static_cast<std::size_t>(corners[i]);
    const std::size_t b = static_cast<std::size_t>(corners[(i + 1) % count]);
    nx += (y[a] - y[b]) * (z[a] + z[b]);
    ny += (z[a] - z[b]) * (x[a] + x[b]);
    nz += (x[a] - x[b]) * (y[a] + y[b]);
  }
  const double nlen = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(nlen > 0)) {  // collinear or coincident corners: no plane to work in
    append_fan(corners, ring.data(), count, triangles);
    return;
  }
  nx /= nlen, ny /= nlen, nz /= nlen;
  // (u, v, n) right-handed, so the polygon winds counter-clockwise in (u, v).
  double ux, uy, uz;
  if (std::abs(nx) < 0.9) {  // u = normalize(ex x n)
    ux = 0, uy = -nz, uz = ny;
  } else {  // u = normalize(ey x n)
    ux = nz, uy = 0, uz = -nx;
  }
  const double ulen = std::sqrt(ux * ux + uy * uy + uz * uz);
  ux /= ulen, uy /= ulen, uz /= ulen;
  const double vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  flat.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t c = static_cast<std::size_t>(corners[i]);
    flat[i] = {x[c] * ux + y[c] * uy + z[c] * uz, x[c] * vx + y[c] * vy + z[c] * vz};
  }

  // An ear (prev, cur, next) is a convex corner whose triangle holds no other
  // remaining corner; cutting it off leaves a simple polygon.
  auto is_ear = [&](std::size_t k, std::size_t n) {
    const P2& a = flat[ring[(k + n - 1) % n]];
    const P2& b = flat[ring[k]];
    const P2& c = flat[ring[(k + 1) % n]];
    if (!(cross2(a, b, c) > 0)) return false;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k || j == (k + 1) % n || j == (k + n - 1) % n) continue;
      const P2& p = flat[ring[j]];
      if (cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0) return false;
    }
    return true;
  };

  std::size_t n = count;
  while (n > 3) {
    std::size_t chosen = n;  // n means "no ear found"
    if (n <= kBestEarLimit) {
      double best = -1;
      for (std::size_t k = 0; k < n; ++k) {
        if (!is_ear(k, n)) continue;
        const double q =
            smallest_angle(flat[ring[(k + n - 1) % n]], flat[ring[k]], flat[ring[(k + 1) % n]]);
        if (q > best) best = q, chosen = k;
      }
    } else {
      for (std::size_t k = 0; k < n && chosen == n; ++k)
        if (is_ear(k, n)) chosen = k;
    }
    if (chosen == n) {  // self-intersecting or degenerate: give up gracefully
      append_fan(corners, ring.data(), n, triangles);
      return;
    }
    triangles.push_back(corners[ring[(chosen + n - 1) % n]]);
    triangles.push_back(corners[ring[chosen]]);
    triangles.push_back(corners[ring[(chosen + 1) % n]]);
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(chosen));
    --n;
  }
  triangles.push_back(corners[ring[0]]);
  triangles.push_back(corners[ring[1]]);
  triangles.push_back(corners[ring[2]]);
}

}  // namespace ninety
