// Meshes with boundary: planar domain with holes, hemisphere, open cylinder;
// see open_surfaces.h.
#include "generate/open_surfaces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "generate/delaunay_2d.h"
#include "generate/edge_index.h"
#include "generate/rng.h"
#include "mesh/degrees.h"

namespace ninety::generate {

namespace {

struct P2 {
  double x, y;
};
using Polygon = std::vector<P2>;

// Crossing-number point-in-polygon test.
bool inside(const Polygon& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const P2 a = poly[i], b = poly[j];
    if ((a.y > y) != (b.y > y) && x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

bool in_domain(const std::vector<Polygon>& loops, double x, double y) {
  if (!inside(loops[0], x, y)) return false;
  for (std::size_t h = 1; h < loops.size(); ++h) {
    if (inside(loops[h], x, y)) return false;
  }
  return true;
}

double segment_distance2(P2 a, P2 b, P2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

// A sparse bucket grid over [-extent, extent]^2: sorted (cell, item) pairs.
class Buckets {
 public:
  Buckets(double cell, double extent) : cell_(cell), extent_(extent) {
    dim_ = static_cast<int64_t>(std::ceil(2.0 * extent / cell)) + 1;
  }
  int64_t coord(double v) const {
    return std::clamp(static_cast<int64_t>(std::floor((v + extent_) / cell_)), int64_t{0}, dim_ - 1);
  }
  void add_box(double x0, double y0, double x1, double y1, int32_t item) {
    for (int64_t j = coord(y0); j <= coord(y1); ++j)
      for (int64_t i = coord(x0); i <= coord(x1); ++i) pairs_.push_back({j * dim_ + i, item});
  }
  void finish() { std::sort(pairs_.begin(), pairs_.end()); }
  template <class F>
  void for_each_near(double x0, double y0, double x1, double y1, F&& f) const {
    for (int64_t j = coord(y0); j <= coord(y1); ++j) {
      for (int64_t i = coord(x0); i <= coord(x1); ++i) {
        const int64_t key = j * dim_ + i;
        auto it = std::lower_bound(pairs_.begin(), pairs_.end(), std::make_pair(key, INT32_MIN));
        for (; it != pairs_.end() && it->first == key; ++it) f(it->second);
      }
    }
  }
  bool cell_used(double x, double y) const {
    const int64_t key = coord(y) * dim_ + coord(x);
    auto it = std::lower_bound(pairs_.begin(), pairs_.end(), std::make_pair(key, INT32_MIN));
    return it != pairs_.end() && it->first == key;
  }

 private:
  double cell_, extent_;
  int64_t dim_ = 1;
  std::vector<std::pair<int64_t, int32_t>> pairs_;
};

}  // namespace

FlatMesh planar_polygon_with_holes(double h, uint64_t seed) {
  if (!(h >= 2e-4 && h <= 0.1))
    throw std::invalid_argument("planar_polygon_with_holes: target_edge must be in [2e-4, 0.1]");
  Rng rng(seed);

  // The domain: a star-like outer polygon and two polygonal holes.
  std::vector<Polygon> shape(3);
  {
    const int tips = 7;
    const double phase = rng.uniform(0.0, 2 * kPi / tips);
    for (int i = 0; i < 2 * tips; ++i) {
      const double r = i % 2 == 0 ? 1.0 : 0.72, a = phase + i * kPi / tips;
      shape[0].push_back({r * std::cos(a), r * std::sin(a)});
    }
    const double sx = -0.3 + rng.uniform(-0.03, 0.03), sy = 0.1 + rng.uniform(-0.03, 0.03);
    const double rot = rng.uniform(0.0, kPi / 2);
    for (int i = 0; i < 4; ++i) {
      const double a = rot + kPi / 4 + i * kPi / 2, r = 0.15 * std::sqrt(2.0);
      shape[1].push_back({sx + r * std::cos(a), sy + r * std::sin(a)});
    }
    const double px = 0.28 + rng.uniform(-0.03, 0.03), py = -0.2 + rng.uniform(-0.03, 0.03);
    const double rot5 = rng.uniform(0.0, 2 * kPi / 5);
    for (int i = 0; i < 5; ++i) {
      const double a = rot5 + i * 2 * kPi / 5;
      shape[2].push_back({px + 0.16 * std::cos(a), py + 0.16 * std::sin(a)});
    }
  }

  // Boundary points, about 0.9 h apart with jittered spacing.
  std::vector<P2> pts;
  std::vector<std::vector<int32_t>> loops(shape.size());
  for (std::size_t l = 0; l < shape.size(); ++l) {
    const Polygon& poly = shape[l];
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P2 a = poly[i], b = poly[(i + 1) % poly.size()];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const int k = std::max(1, static_cast<int>(std::ceil(len / (0.9 * h))));
      loops[l].push_back(static_cast<int32_t>(pts.size()));
      pts.push_back(a);
      for (int s = 1; s < k; ++s) {
        const double t = (s + rng.uniform(-0.15, 0.15)) / k;
        loops[l].push_back(static_cast<int32_t>(pts.size()));
        pts.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      }
    }
  }

  // Split boundary segments whose diametral circle holds another boundary
  // point (with a 5% margin) until none does.
  for (int round = 0;; ++round) {
    if (round == 40) throw std::logic_error("planar_polygon_with_holes: segment splitting did not converge");
    Buckets grid(h, 1.1);
    for (std::size_t i = 0; i < pts.size(); ++i)
      grid.add_box(pts[i].x, pts[i].y, pts[i].x, pts[i].y, static_cast<int32_t>(i));
    grid.finish();
    bool split_any = false;
    for (auto& loop : loops) {
      std::vector<int32_t> refined;
      refined.reserve(loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const int32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        const P2 m{0.5 * (pts[a].x + pts[b].x), 0.5 * (pts[a].y + pts[b].y)};
        const double r = 0.5 * 1.05 * std::hypot(pts[b].x - pts[a].x, pts[b].y - pts[a].y);
        bool encroached = false;
        grid.for_each_near(m.x - r, m.y - r, m.x + r, m.y + r, [&](int32_t q) {
          if (q != a && q != b && std::hypot(pts[q].x - m.x, pts[q].y - m.y) < r) encroached = true;
        });
        refined.push_back(a);
        if (encroached) {
          refined.push_back(static_cast<int32_t>(pts.size()));
          pts.push_back(m);
          split_any = true;
        }
      }
      loop.swap(refined);
    }
    if (!split_any) break;
  }
  const std::size_t num_boundary = pts.size();

  // Interior: a jittered hexagonal lattice, kept at least 0.65 h away from
  // the boundary (segments are at most ~1.17 h long, so no interior point is
  // in a segment's diametral circle).
  {
    const double keep_off = 0.65 * h;
    const double cell = std::max(h, 2.2 / 2048.0);
    Buckets near(cell, 1.1);
    int32_t seg = 0;
    std::vector<std::pair<int32_t, int32_t>> segments;
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i, ++seg) {
        const P2 a = pts[loop[i]], b = pts[loop[(i + 1) % loop.size()]];
        segments.push_back({loop[i], loop[(i + 1) % loop.size()]});
        near.add_box(std::min(a.x, b.x) - keep_off, std::min(a.y, b.y) - keep_off,
                     std::max(a.x, b.x) + keep_off, std::max(a.y, b.y) + keep_off, seg);
      }
    }
    near.finish();
    const double row = 0.5 * std::sqrt(3.0) * h;
    const auto rows = static_cast<int64_t>(std::ceil(2.0 / row)) + 1;
    const auto cols = static_cast<int64_t>(std::ceil(2.0 / h)) + 1;
    pts.reserve(num_boundary + static_cast<std::size_t>(rows * cols * 3 / 4));
    for (int64_t r = 0; r < rows; ++r) {
      for (int64_t c = 0; c < cols; ++c) {
        const double jx = rng.uniform(-0.45, 0.45) * h, jy = rng.uniform(-0.45, 0.45) * row;
        const P2 p{-1.0 + (static_cast<double>(c) + 0.5 * static_cast<double>(r & 1)) * h + jx,
                   -1.0 + static_cast<double>(r) * row + jy};
        if (!in_domain(shape, p.x, p.y)) continue;
        bool too_close = false;
        if (near.cell_used(p.x, p.y)) {
          near.for_each_near(p.x, p.y, p.x, p.y, [&](int32_t s) {
            const auto& [a, b] = segments[s];
            if (segment_distance2(pts[a], pts[b], p) < keep_off * keep_off) too_close = true;
          });
        }
        if (!too_close) pts.push_back(p);
      }
    }
  }

  std::vector<double> xs(pts.size()), ys(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    xs[i] = pts[i].x;
    ys[i] = pts[i].y;
  }
  std::vector<int32_t> tris = delaunay_2d(xs, ys);
  {
    const EdgeIndex edges(tris, pts.size());
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        if (edges.id(loop[i], loop[(i + 1) % loop.size()]) < 0)
          throw std::logic_error("planar_polygon_with_holes: a boundary segment is missing");
      }
    }
  }

  // Keep the triangles inside the domain (each lies wholly on one side of
  // every boundary segment, so its centroid decides) and renumber.
  FlatMesh mesh;
  std::vector<int32_t> remap(pts.size(), -1);
  std::vector<int32_t> kept;
  kept.reserve(tris.size());
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    const double cx = (xs[tris[t]] + xs[tris[t + 1]] + xs[tris[t + 2]]) / 3.0;
    const double cy = (ys[tris[t]] + ys[tris[t + 1]] + ys[tris[t + 2]]) / 3.0;
    if (in_domain(shape, cx, cy)) kept.insert(kept.end(), tris.begin() + static_cast<std::ptrdiff_t>(t),
                                              tris.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  mesh.faces.reserve(kept.size());
  mesh.x.reserve(pts.size());
  mesh.y.reserve(pts.size());
  mesh.z.reserve(pts.size());
  for (int32_t v : kept) {
    if (remap[v] < 0) {
      remap[v] = static_cast<int32_t>(mesh.x.size());
      mesh.add_vertex(xs[v], ys[v], 0.0);
    }
    mesh.faces.push_back(remap[v]);
  }
  return mesh;
}

FlatMesh hemisphere(int n, uint64_t seed) {
  if (n < 1) throw std::invalid_argument("hemisphere: resolution must be >= 1");
  if (n > 16000) throw std::invalid_argument("hemisphere: resolution too large");
  Rng rng(seed);
  // Lattice points (i, j) with |i| + |j| <= n of the diamond |u| + |v| <= 1,
  // row by row; the diamond is the upper half of an octahedron seen from +z.
  std::vector<int64_t> row_begin(2 * static_cast<std::size_t>(n) + 2, 0);
  for (int j = -n; j <= n; ++j) row_begin[j + n + 1] = row_begin[j + n] + 2 * (n - std::abs(j)) + 1;
  auto id = [&](int i, int j) { return static_cast<int32_t>(row_begin[j + n] + i + (n - std::abs(j))); };
  FlatMesh mesh;
  const auto nv = static_cast<std::size_t>(row_begin.back());
  mesh.x.reserve(nv);
  mesh.y.reserve(nv);
  mesh.z.reserve(nv);
  const double jitter = 0.15 / n;  // keeps every parameter triangle positively oriented
  for (int j = -n; j <= n; ++j) {
    for (int i = -(n - std::abs(j)); i <= n - std::abs(j); ++i) {
      const double r = jitter * std::sqrt(rng.u01()), a = 2 * kPi * rng.u01();
      double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      if (std::abs(i) + std::abs(j) < n) {
        u += r * std::cos(a);
        v += r * std::sin(a);
      } else if (i != 0 && j != 0) {  // on the equator, not an octahedron vertex: slide along it
        const double d = jitter * (2.0 * rng.u01() - 1.0);
        u += d * (i > 0 ? 1.0 : -1.0);
        v -= d * (j > 0 ? 1.0 : -1.0);
      }
      const bool equator = std::abs(i) + std::abs(j) == n;
      const double w = equator ? 0.0 : std::max(0.0, 1.0 - std::abs(u) - std::abs(v));
      const double len = std::sqrt(u * u + v * v + w * w);
      mesh.add_vertex(u / len, v / len, w / len);
    }
  }
  mesh.faces.reserve(12 * static_cast<std::size_t>(n) * n);
  auto in = [n](int i, int j) { return std::abs(i) + std::abs(j) <= n; };
  auto add = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    if (in(i0, j0) && in(i1, j1) && in(i2, j2)) mesh.add_face(id(i0, j0), id(i1, j1), id(i2, j2));
  };
  for (int j = -n; j < n; ++j) {
    for (int i = -n; i < n; ++i) {
      // Squares cut by the equator must use the diagonal parallel to the
      // diamond's edge in their quadrant (only one half is inside); the others
      // take a random diagonal, which makes the triangles irregular.
      const bool edge_parallel = (2 * i + 1) * (2 * j + 1) > 0;
      const bool cut = !(in(i, j) && in(i + 1, j) && in(i, j + 1) && in(i + 1, j + 1));
      const bool random_bit = (rng.next_u64() >> 63) != 0;
      if (cut ? edge_parallel : random_bit) {
        add(i, j, i + 1, j, i, j + 1);
        add(i + 1, j, i + 1, j + 1, i, j + 1);
      } else {
        add(i, j, i + 1, j, i + 1, j + 1);
        add(i, j, i + 1, j + 1, i, j + 1);
      }
    }
  }
  return mesh;
}

FlatMesh open_cylinder(int around, int along, uint64_t seed) {
  if (around < 3 || along < 1) throw std::invalid_argument("open_cylinder: needs around >= 3 and along >= 1");
  if (static_cast<int64_t>(around) * (along + 1) > std::numeric_limits<int32_t>::max() / 4)
    throw std::invalid_argument("open_cylinder: too many vertices");
  Rng rng(seed);
  const double dtheta = 2 * kPi / around;
  const double dz = 0.85 * 2.0 * std::sin(kPi / around);  // a bit shorter than the ring chord
  FlatMesh mesh;
  const std::size_t nv = static_cast<std::size_t>(around) * static_cast<std::size_t>(along + 1);
  mesh.x.reserve(nv);
  mesh.y.reserve(nv);
  mesh.z.reserve(nv);
  // Jitter of at most 0.15 spacing per parameter keeps every (theta, z)
  // triangle positively oriented; boundary rings stay planar.
  for (int l = 0; l <= along; ++l) {
    for (int k = 0; k < around; ++k) {
      const double t = (k + rng.uniform(-0.15, 0.15)) * dtheta;
      const double jz = rng.uniform(-0.15, 0.15);
      const double z = (l + ((l == 0 || l == along) ? 0.0 : jz) - 0.5 * along) * dz;
      mesh.add_vertex(std::cos(t), std::sin(t), z);
    }
  }
  mesh.faces.reserve(6 * static_cast<std::size_t>(around) * static_cast<std::size_t>(along));
  auto id = [around](int k, int l) { return static_cast<int32_t>(l * around + (k % around)); };
  for (int l = 0; l < along; ++l) {
    for (int k = 0; k < around; ++k) {
      // Counter-clockwise in (theta, z) is outward on the cylinder.
      if (rng.next_u64() >> 63) {
        mesh.add_face(id(k, l), id(k + 1, l), id(k + 1, l + 1));
        mesh.add_face(id(k, l), id(k + 1, l + 1), id(k, l + 1));
      } else {
        mesh.add_face(id(k, l), id(k + 1, l), id(k, l + 1));
        mesh.add_face(id(k + 1, l), id(k + 1, l + 1), id(k, l + 1));
      }
    }
  }
  return mesh;
}

}  // namespace ninety::generate
