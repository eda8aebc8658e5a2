// Tests of the mesh generators in tools/generate: every generator must give a
// valid, consistently oriented manifold with the expected topology, no
// zero-area face, and the same arrays for the same seed. The checks are local
// helpers on purpose (independent of src/quality).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "generate/delaunay_2d.h"
#include "generate/implicit_shapes.h"
#include "generate/jitter.h"
#include "generate/machined_parts.h"
#include "generate/marching_cubes.h"
#include "generate/open_surfaces.h"
#include "generate/punch_holes.h"
#include "generate/rng.h"
#include "generate/subdivide.h"
#include "mesh/degrees.h"
#include "quality/mesh_stats.h"

using ninety::FlatMesh;
using ninety::kDegreesPerRadian;
using ninety::kPi;
namespace gen = ninety::generate;

namespace {

struct TopologyReport {
  bool indices_valid = true;
  std::size_t repeated_vertex_faces = 0;  // faces using a vertex twice
  std::size_t unreferenced_vertices = 0;
  std::size_t duplicate_directed_edges = 0;  // orientation clash or > 2 faces
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;  // undirected edges with 1 face
  std::size_t overused_edges = 0;  // undirected edges with > 2 faces
  std::size_t nonmanifold_vertices = 0;  // fan around the vertex not one disk/half-disk
  std::size_t boundary_loops = 0;
  long euler = 0;
};

uint64_t key(int32_t a, int32_t b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

TopologyReport topology(const FlatMesh& m) {
  TopologyReport r;
  const std::size_t nv = m.num_vertices(), nf = m.num_faces();
  std::vector<uint8_t> referenced(nv, 0);
  for (int32_t v : m.faces) {
    if (v < 0 || static_cast<std::size_t>(v) >= nv) {
      r.indices_valid = false;
      return r;
    }
    referenced[v] = 1;
  }
  for (uint8_t used : referenced) r.unreferenced_vertices += used ? 0 : 1;
  std::vector<uint64_t> directed, undirected;
  directed.reserve(3 * nf);
  undirected.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const int32_t* t = &m.faces[3 * f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) ++r.repeated_vertex_faces;
    for (int k = 0; k < 3; ++k) {
      const int32_t a = t[k], b = t[(k + 1) % 3];
      directed.push_back(key(a, b));
      undirected.push_back(key(std::min(a, b), std::max(a, b)));
    }
  }
  std::sort(directed.begin(), directed.end());
  std::sort(undirected.begin(), undirected.end());
  for (std::size_t i = 1; i < directed.size(); ++i)
    r.duplicate_directed_edges += directed[i] == directed[i - 1] ? 1 : 0;
  for (std::size_t i = 0; i < undirected.size();) {
    std::size_t j = i;
    while (j < undirected.size() && undirected[j] == undirected[i]) ++j;
    ++r.edges;
    if (j - i == 1) ++r.boundary_edges;
    if (j - i > 2) ++r.overused_edges;
    i = j;
  }
  r.euler = static_cast<long>(nv) - static_cast<long>(r.edges) + static_cast<long>(nf);

  // Vertex fans: corner (v, a, b) of a face is a wedge a -> b around v;
  // wedges chain when one's b is the next one's a. A manifold vertex has one
  // chain: a cycle (interior) or a path (boundary).
  std::vector<uint32_t> begin(nv + 1, 0);
  for (int32_t v : m.faces) ++begin[v + 1];
  for (std::size_t v = 0; v < nv; ++v) begin[v + 1] += begin[v];
  std::vector<std::pair<int32_t, int32_t>> wedge(m.faces.size());
  std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
  for (std::size_t f = 0; f < nf; ++f) {
    const int32_t* t = &m.faces[3 * f];
    for (int k = 0; k < 3; ++k) wedge[fill[t[k]]++] = {t[(k + 1) % 3], t[(k + 2) % 3]};
  }
  std::vector<std::size_t> boundary_out(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    auto* w0 = wedge.data() + begin[v];
    auto* w1 = wedge.data() + begin[v + 1];
    const std::size_t deg = static_cast<std::size_t>(w1 - w0);
    if (deg == 0) continue;
    std::sort(w0, w1);
    // Start from a wedge whose `a` is no wedge's `b` (boundary), else anywhere.
    std::size_t start = 0;
    for (std::size_t i = 0; i < deg; ++i) {
      bool is_b = false;
      for (std::size_t j = 0; j < deg; ++j) is_b = is_b || w0[j].second == w0[i].first;
      if (!is_b) {
        start = i;
        ++boundary_out[v];
      }
    }
    std::size_t visited = 1;
    int32_t at = w0[start].second;
    while (visited < deg) {
      auto it = std::lower_bound(w0, w1, std::make_pair(at, INT32_MIN));
      if (it == w1 || it->first != at) break;
      at = it->second;
      ++visited;
    }
    if (visited != deg || boundary_out[v] > 1) ++r.nonmanifold_vertices;
  }
  // Boundary loops: boundary half-edges (no twin), each boundary vertex has
  // exactly one outgoing one when the mesh is manifold.
  std::vector<int32_t> next(nv, -1);
  for (std::size_t f = 0; f < nf; ++f) {
    const int32_t* t = &m.faces[3 * f];
    for (int k = 0; k < 3; ++k) {
      const int32_t a = t[k], b = t[(k + 1) % 3];
      if (!std::binary_search(directed.begin(), directed.end(), key(b, a))) next[a] = b;
    }
  }
  std::vector<uint8_t> seen(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    if (next[v] < 0 || seen[v]) continue;
    ++r.boundary_loops;
    for (int32_t u = static_cast<int32_t>(v); u >= 0 && !seen[u]; u = next[u]) seen[u] = 1;
  }
  return r;
}

void require_manifold(const FlatMesh& m, bool closed) {
  const TopologyReport r = topology(m);
  REQUIRE(m.num_faces() > 0);
  REQUIRE(r.indices_valid);
  CHECK(r.repeated_vertex_faces == 0);
  CHECK(r.unreferenced_vertices == 0);
  CHECK(r.duplicate_directed_edges == 0);
  CHECK(r.overused_edges == 0);
  CHECK(r.nonmanifold_vertices == 0);
  if (closed) CHECK(r.boundary_edges == 0);
}

struct Geometry {
  double signed_volume = 0.0;
  double min_area = 1e300;
  double mean_edge = 0.0;
  double min_angle_deg = 180.0;
  double max_angle_deg = 0.0;
  double obtuse_fraction = 0.0;
};

Geometry geometry(const FlatMesh& m) {
  Geometry g;
  std::size_t obtuse = 0;
  double edge_sum = 0.0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    double p[3][3];
    for (int k = 0; k < 3; ++k) {
      const int32_t v = m.faces[3 * f + k];
      p[k][0] = m.x[v];
      p[k][1] = m.y[v];
      p[k][2] = m.z[v];
    }
    g.signed_volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                        p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                        p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) / 6.0;
    double e[3][3], len2[3];
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) e[k][c] = p[(k + 1) % 3][c] - p[k][c];
      len2[k] = e[k][0] * e[k][0] + e[k][1] * e[k][1] + e[k][2] * e[k][2];
      edge_sum += std::sqrt(len2[k]);
    }
    const double cx = e[0][1] * e[1][2] - e[0][2] * e[1][1];
    const double cy = e[0][2] * e[1][0] - e[0][0] * e[1][2];
    const double cz = e[0][0] * e[1][1] - e[0][1] * e[1][0];
    const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
    g.min_area = std::min(g.min_area, 0.5 * cross);
    bool is_obtuse = false;
    for (int k = 0; k < 3; ++k) {
      // angle at vertex k between edges k (out) and k-1 (in, reversed)
      const double* a = e[k];
      const double* b = e[(k + 2) % 3];
      const double dot = -(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
      const double ang = std::atan2(cross, dot) * kDegreesPerRadian;
      g.min_angle_deg = std::min(g.min_angle_deg, ang);
      g.max_angle_deg = std::max(g.max_angle_deg, ang);
      is_obtuse = is_obtuse || dot < 0.0;
    }
    obtuse += is_obtuse ? 1 : 0;
  }
  g.mean_edge = edge_sum / (3.0 * static_cast<double>(std::max<std::size_t>(m.num_faces(), 1)));
  g.obtuse_fraction = static_cast<double>(obtuse) / static_cast<double>(std::max<std::size_t>(m.num_faces(), 1));
  return g;
}

bool identical(const FlatMesh& a, const FlatMesh& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.faces == b.faces;
}

double cell_size(gen::Shape kind, int resolution) {
  const gen::ImplicitShape s = gen::make_shape(kind, 1);
  double longest = 0.0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, s.hi[a] - s.lo[a]);
  return longest / resolution;
}

}  // namespace

// ---------------------------------------------------------------------------
// Marching cubes and implicit shapes

TEST_CASE("generate: marching cubes sphere is a closed outward genus-0 manifold", "[generate]") {
  const int res = 64;
  const FlatMesh m = gen::isosurface(gen::Shape::Sphere, res, 7);
  require_manifold(m, true);
  const TopologyReport t = topology(m);
  CHECK(t.euler == 2);
  CHECK(m.num_faces() > 20000);
  CHECK(m.num_faces() < 60000);
  const Geometry g = geometry(m);
  const double h = cell_size(gen::Shape::Sphere, res);
  CHECK(g.signed_volume == Approx(4.0 / 3.0 * kPi ).epsilon(0.02));
  CHECK(g.min_area > 1e-12 * h * h);
  CHECK(g.min_angle_deg > 0.0);
  std::printf("marching cubes sphere res %d: %zu triangles, obtuse %.1f%%, min angle %.3g deg, "
              "max angle %.2f deg, min area %.3g cell^2\n",
              res, m.num_faces(), 100.0 * g.obtuse_fraction, g.min_angle_deg, g.max_angle_deg,
              g.min_area / (h * h));
  CHECK(g.obtuse_fraction > 0.2);
}

TEST_CASE("generate: isosurface shapes are closed manifolds with the right topology", "[generate]") {
  for (gen::Shape kind : {gen::Shape::Sphere, gen::Shape::Torus, gen::Shape::Blobs, gen::Shape::GyroidBall}) {
    for (int res : {12, 37, 80}) {
      INFO(gen::shape_name(kind) << " at resolution " << res);
      const FlatMesh m = gen::isosurface(kind, res, 3);
      require_manifold(m, true);
      const TopologyReport t = topology(m);
      const Geometry g = geometry(m);
      const double h = cell_size(kind, res);
      CHECK(g.signed_volume > 0.0);
      CHECK(g.min_area > 1e-12 * h * h);
      CHECK(t.euler % 2 == 0);
      if (kind == gen::Shape::Sphere) CHECK(t.euler == 2);
      if (kind == gen::Shape::Torus && res >= 37) CHECK(t.euler == 0);
      if (res == 80)
        std::printf("%-12s res %d: %zu triangles, euler %ld, obtuse %.1f%%, min angle %.3g deg\n",
                    gen::shape_name(kind), res, m.num_faces(), t.euler, 100.0 * g.obtuse_fraction,
                    g.min_angle_deg);
    }
  }
}

TEST_CASE("generate: marching cubes stays manifold on a random field full of ambiguous cells", "[generate]") {
  // White noise on the samples: every sign pattern and every ambiguous face
  // resolution occurs many times, including loops that need a centroid fan.
  const int n = 28;
  for (uint64_t seed : {1u, 2u, 3u}) {
    const gen::ScalarField noise = [seed, n](double x, double y, double z) {
      const auto ix = static_cast<uint64_t>(std::lround(x * n));
      const auto iy = static_cast<uint64_t>(std::lround(y * n));
      const auto iz = static_cast<uint64_t>(std::lround(z * n));
      const uint64_t hsh = gen::splitmix64(seed * 0x1000003ull + (ix * 73856093ull) ^ (iy * 19349663ull) ^ (iz * 83492791ull));
      return static_cast<double>(hsh >> 11) * (1.0 / 9007199254740992.0) - 0.45;
    };
    gen::Grid grid;
    grid.cells = {n, n, n};
    const FlatMesh m = gen::marching_cubes(noise, grid);
    INFO("seed " << seed);
    require_manifold(m, true);
    const Geometry g = geometry(m);
    CHECK(g.signed_volume > 0.0);
    CHECK(g.min_area > 1e-12 / (n * n));
    CHECK(topology(m).euler % 2 == 0);
  }
}

TEST_CASE("generate: marching cubes surface that leaves the box is open unless closed at the box", "[generate]") {
  const gen::ScalarField ball = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z) - 1.0; };
  gen::Grid grid;
  grid.lo = {0.0, -1.5, -1.5};  // cuts the sphere in half
  grid.hi = {1.5, 1.5, 1.5};
  grid.cells = {15, 30, 30};
  gen::MarchingCubesOptions open;
  open.close_at_box = false;
  const FlatMesh half = gen::marching_cubes(ball, grid, open);
  require_manifold(half, false);
  const TopologyReport t = topology(half);
  CHECK(t.boundary_loops == 1);
  CHECK(t.euler == 1);
  const FlatMesh closed = gen::marching_cubes(ball, grid);
  require_manifold(closed, true);
  CHECK(topology(closed).euler == 2);
  CHECK(geometry(closed).signed_volume == Approx(2.0 / 3.0 * kPi).epsilon(0.03));
}

TEST_CASE("generate: marching cubes grid set-up and argument checks", "[generate]") {
  const gen::Grid g = gen::Grid::cubic({0, 0, 0}, {2.0, 1.0, 0.25}, 16);
  CHECK(g.cells[0] == 16);
  CHECK(g.cells[1] == 8);
  CHECK(g.cells[2] == 2);
  CHECK(g.hi[2] == Approx(0.25));
  const gen::ScalarField f = [](double x, double, double) { return x - 0.5; };
  gen::Grid bad;
  bad.cells = {0, 4, 4};
  CHECK_THROWS_AS(gen::marching_cubes(f, bad), std::invalid_argument);
  CHECK_THROWS_AS(gen::marching_cubes(gen::ScalarField{}, g), std::invalid_argument);
  CHECK_THROWS_AS(gen::isosurface(gen::Shape::Sphere, 1, 1), std::invalid_argument);
  // A plane through the box, closed at the box: a box-shaped closed surface
  // (its edges chamfered by about a cell, as the outer sample layer is outside).
  const FlatMesh slab = gen::marching_cubes(f, gen::Grid::cubic({0, 0, 0}, {2.0, 1.0, 0.25}, 128));
  require_manifold(slab, true);
  CHECK(topology(slab).euler == 2);
  CHECK(geometry(slab).signed_volume < 0.5 * 1.0 * 0.25);
  CHECK(geometry(slab).signed_volume > 0.85 * 0.5 * 1.0 * 0.25);
}

TEST_CASE("generate: empty-space skipping does not change the mesh", "[generate]") {
  const gen::ImplicitShape s = gen::make_shape(gen::Shape::Torus, 11);
  const gen::Grid grid = gen::Grid::cubic(s.lo, s.hi, 50);
  gen::MarchingCubesOptions skip, dense;
  skip.lipschitz = s.lipschitz;
  dense.lipschitz = 0.0;
  const FlatMesh a = gen::marching_cubes(s.field, grid, skip);
  const FlatMesh b = gen::marching_cubes(s.field, grid, dense);
  CHECK(a.num_faces() == b.num_faces());
  CHECK(a.num_vertices() == b.num_vertices());
  // Same triangles up to vertex order: compare sorted position triples.
  auto canon = [](const FlatMesh& m) {
    std::vector<std::array<double, 9>> tris;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      std::array<std::array<double, 3>, 3> p;
      for (int k = 0; k < 3; ++k) {
        const int32_t v = m.faces[3 * f + k];
        p[k] = {m.x[v], m.y[v], m.z[v]};
      }
      std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
      tris.push_back({p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], p[2][0], p[2][1], p[2][2]});
    }
    std::sort(tris.begin(), tris.end());
    return tris;
  };
  CHECK(canon(a) == canon(b));
}

TEST_CASE("generate: isosurfaces are deterministic per seed", "[generate]") {
  for (gen::Shape kind : {gen::Shape::Sphere, gen::Shape::Torus, gen::Shape::Blobs, gen::Shape::GyroidBall}) {
    INFO(gen::shape_name(kind));
    const FlatMesh a = gen::isosurface(kind, 30, 5);
    const FlatMesh b = gen::isosurface(kind, 30, 5);
    const FlatMesh c = gen::isosurface(kind, 30, 6);
    CHECK(identical(a, b));
    CHECK_FALSE(identical(a, c));
  }
}

TEST_CASE("generate: shape_by_triangle_count lands near the target", "[generate]") {
  for (gen::Shape kind : {gen::Shape::Sphere, gen::Shape::Torus, gen::Shape::Blobs, gen::Shape::GyroidBall}) {
    for (std::size_t target : {5000u, 60000u}) {
      INFO(gen::shape_name(kind) << " target " << target);
      const FlatMesh m = gen::shape_by_triangle_count(kind, target, 2);
      const double ratio = static_cast<double>(m.num_faces()) / static_cast<double>(target);
      CHECK(ratio > 0.8);
      CHECK(ratio < 1.2);
    }
  }
  CHECK(gen::shape_from_name("gyroid_ball") == gen::Shape::GyroidBall);
  CHECK(gen::resolution_for_triangle_count(gen::Shape::Sphere, 60000, 2) > 40);
  CHECK_FALSE(gen::shape_from_name("cube").has_value());
}

// ---------------------------------------------------------------------------
// Delaunay, subdivision, jitter

namespace {

double face_cross_z(const FlatMesh& m, std::size_t f) {
  const int32_t a = m.faces[3 * f], b = m.faces[3 * f + 1], c = m.faces[3 * f + 2];
  return (m.x[b] - m.x[a]) * (m.y[c] - m.y[a]) - (m.y[b] - m.y[a]) * (m.x[c] - m.x[a]);
}

std::array<double, 3> face_normal(const FlatMesh& m, std::size_t f) {
  const int32_t a = m.faces[3 * f], b = m.faces[3 * f + 1], c = m.faces[3 * f + 2];
  const double ux = m.x[b] - m.x[a], uy = m.y[b] - m.y[a], uz = m.z[b] - m.z[a];
  const double vx = m.x[c] - m.x[a], vy = m.y[c] - m.y[a], vz = m.z[c] - m.z[a];
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

std::array<double, 3> face_centroid(const FlatMesh& m, std::size_t f) {
  std::array<double, 3> c{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const int32_t v = m.faces[3 * f + k];
    c[0] += m.x[v] / 3;
    c[1] += m.y[v] / 3;
    c[2] += m.z[v] / 3;
  }
  return c;
}

}  // namespace

TEST_CASE("generate: delaunay_2d triangulates the hull with empty circumcircles", "[generate]") {
  gen::Rng rng(99);
  std::vector<double> x, y;
  for (int i = 0; i < 400; ++i) {
    x.push_back(rng.u01());
    y.push_back(rng.u01());
  }
  // Plus an exact lattice: many cocircular quadruples and collinear rows.
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      x.push_back(2.0 + i * 0.1);
      y.push_back(j * 0.1);
    }
  const std::vector<int32_t> t = gen::delaunay_2d(x, y);
  FlatMesh m;
  for (std::size_t i = 0; i < x.size(); ++i) m.add_vertex(x[i], y[i], 0.0);
  m.faces = t;
  require_manifold(m, false);
  CHECK(topology(m).euler == 1);
  CHECK(topology(m).boundary_loops == 1);
  double area = 0.0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    CHECK(face_cross_z(m, f) > 0.0);
    area += 0.5 * face_cross_z(m, f);
  }
  CHECK(area > 1.0);  // covers both clouds and the gap between them
  // Empty circumcircles (random part only: lattice quadruples are cocircular).
  std::size_t violations = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const int32_t a = t[3 * f], b = t[3 * f + 1], c = t[3 * f + 2];
    if (a >= 400 || b >= 400 || c >= 400) continue;
    for (int32_t d = 0; d < 400; ++d) {
      if (d == a || d == b || d == c) continue;
      const double adx = x[a] - x[d], ady = y[a] - y[d], bdx = x[b] - x[d], bdy = y[b] - y[d];
      const double cdx = x[c] - x[d], cdy = y[c] - y[d];
      const double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                         (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
      violations += det > 1e-12 ? 1 : 0;
    }
  }
  CHECK(violations == 0);
}

TEST_CASE("generate: subdivide_midpoint splits every face in four and keeps topology", "[generate]") {
  const FlatMesh closed = gen::isosurface(gen::Shape::Torus, 20, 1);
  const FlatMesh open = gen::open_cylinder(12, 5, 3);
  for (const FlatMesh* in : {&closed, &open}) {
    const TopologyReport before = topology(*in);
    const FlatMesh once = gen::subdivide_midpoint(*in, 1);
    const FlatMesh twice = gen::subdivide_midpoint(*in, 2);
    CHECK(once.num_faces() == 4 * in->num_faces());
    CHECK(once.num_vertices() == in->num_vertices() + before.edges);
    CHECK(twice.num_faces() == 16 * in->num_faces());
    require_manifold(twice, before.boundary_edges == 0);
    const TopologyReport after = topology(twice);
    CHECK(after.euler == before.euler);
    CHECK(after.boundary_loops == before.boundary_loops);
    CHECK(after.boundary_edges == 4 * before.boundary_edges);
    CHECK(geometry(twice).signed_volume == Approx(geometry(*in).signed_volume).epsilon(1e-9));
    CHECK(identical(gen::subdivide_midpoint(*in, 0), *in));
  }
  CHECK_THROWS_AS(gen::subdivide_midpoint(closed, -1), std::invalid_argument);
}

TEST_CASE("generate: jitter_vertices moves vertices without flipping or degenerating faces", "[generate]") {
  SECTION("closed marching-cubes mesh") {
    const FlatMesh base = gen::isosurface(gen::Shape::Sphere, 40, 2);
    FlatMesh m = base;
    gen::jitter_vertices(m, 0.35, 17);
    CHECK(m.faces == base.faces);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.num_vertices(); ++v) moved += (m.x[v] != base.x[v] || m.y[v] != base.y[v]) ? 1 : 0;
    CHECK(moved > m.num_vertices() / 2);
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto a = face_normal(base, f), b = face_normal(m, f);
      REQUIRE(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > 0.0);
    }
    const Geometry g = geometry(m);
    CHECK(g.min_area > 1e-12 * g.mean_edge * g.mean_edge);
    CHECK(g.signed_volume == Approx(geometry(base).signed_volume).epsilon(0.01));
    FlatMesh again = base;
    gen::jitter_vertices(again, 0.35, 17);
    CHECK(identical(m, again));
  }
  SECTION("planar mesh keeps its boundary and its plane") {
    const FlatMesh base = gen::planar_polygon_with_holes(0.05, 4);
    FlatMesh m = base;
    gen::jitter_vertices(m, 0.4, 5);
    const TopologyReport t = topology(base);
    (void)t;
    // Boundary vertices: those on a boundary edge.
    std::vector<uint64_t> directed;
    for (std::size_t f = 0; f < base.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) directed.push_back(key(base.faces[3 * f + k], base.faces[3 * f + (k + 1) % 3]));
    std::sort(directed.begin(), directed.end());
    std::size_t boundary = 0, interior_moved = 0, interior = 0;
    std::vector<uint8_t> on_boundary(base.num_vertices(), 0);
    for (uint64_t d : directed) {
      const auto a = static_cast<int32_t>(d >> 32), b = static_cast<int32_t>(d & 0xffffffffu);
      if (!std::binary_search(directed.begin(), directed.end(), key(b, a))) on_boundary[a] = on_boundary[b] = 1;
    }
    for (std::size_t v = 0; v < m.num_vertices(); ++v) {
      CHECK(m.z[v] == 0.0);
      if (on_boundary[v]) {
        ++boundary;
        CHECK((m.x[v] == base.x[v] && m.y[v] == base.y[v]));
      } else {
        ++interior;
        interior_moved += (m.x[v] != base.x[v]) ? 1 : 0;
      }
    }
    CHECK(boundary > 0);
    CHECK(interior_moved > interior * 3 / 4);
    for (std::size_t f = 0; f < m.num_faces(); ++f) REQUIRE(face_cross_z(m, f) > 0.0);
    CHECK(geometry(m).obtuse_fraction > geometry(base).obtuse_fraction);
  }
  CHECK_THROWS_AS([] {
    FlatMesh m = gen::open_cylinder(5, 2, 1);
    gen::jitter_vertices(m, -1.0, 1);
  }(), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Open surfaces

TEST_CASE("generate: planar polygon with holes is a +z manifold with three boundary loops", "[generate]") {
  for (double h : {0.1, 0.04, 0.013}) {
    for (uint64_t seed : {1u, 2u}) {
      INFO("target_edge " << h << " seed " << seed);
      const FlatMesh m = gen::planar_polygon_with_holes(h, seed);
      require_manifold(m, false);
      const TopologyReport t = topology(m);
      CHECK(t.boundary_loops == 3);
      CHECK(t.euler == 1 - 2);
      const double expected = 4.7 / (h * h);
      CHECK(static_cast<double>(m.num_faces()) > 0.6 * expected);
      CHECK(static_cast<double>(m.num_faces()) < 1.4 * expected);
      double area = 0.0;
      bool all_up = true;
      for (std::size_t f = 0; f < m.num_faces(); ++f) {
        all_up = all_up && face_cross_z(m, f) > 1e-12 * h * h;
        area += 0.5 * face_cross_z(m, f);
      }
      CHECK(all_up);
      CHECK(area == Approx(2.187 - 0.09 - 0.0609).epsilon(0.01));
      for (double z : m.z) REQUIRE(z == 0.0);
      const Geometry g = geometry(m);
      CHECK(g.mean_edge == Approx(h).epsilon(0.3));
      if (h < 0.02)
        std::printf("planar domain h %.3f: %zu triangles, obtuse %.1f%%, min angle %.2f deg\n", h, m.num_faces(),
                    100.0 * g.obtuse_fraction, g.min_angle_deg);
    }
  }
  CHECK(identical(gen::planar_polygon_with_holes(0.03, 9), gen::planar_polygon_with_holes(0.03, 9)));
  CHECK_FALSE(identical(gen::planar_polygon_with_holes(0.03, 9), gen::planar_polygon_with_holes(0.03, 10)));
  CHECK_THROWS_AS(gen::planar_polygon_with_holes(0.5, 1), std::invalid_argument);
}

TEST_CASE("generate: hemisphere is an outward disk on the unit sphere", "[generate]") {
  for (int n : {1, 2, 7, 40}) {
    INFO("resolution " << n);
    const FlatMesh m = gen::hemisphere(n, 3);
    CHECK(m.num_faces() == static_cast<std::size_t>(4 * n * n));
    require_manifold(m, false);
    const TopologyReport t = topology(m);
    CHECK(t.boundary_loops == 1);
    CHECK(t.euler == 1);
    for (std::size_t v = 0; v < m.num_vertices(); ++v) {
      REQUIRE(std::sqrt(m.x[v] * m.x[v] + m.y[v] * m.y[v] + m.z[v] * m.z[v]) == Approx(1.0).epsilon(1e-12));
      REQUIRE(m.z[v] >= 0.0);
    }
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto nrm = face_normal(m, f), c = face_centroid(m, f);
      REQUIRE(nrm[0] * c[0] + nrm[1] * c[1] + nrm[2] * c[2] > 0.0);
    }
    const Geometry g = geometry(m);
    CHECK(g.min_area > 1e-12 * g.mean_edge * g.mean_edge);
    if (n == 40) {
      CHECK(g.obtuse_fraction > 0.2);
      std::printf("hemisphere n %d: %zu triangles, obtuse %.1f%%, min angle %.2f deg\n", n, m.num_faces(),
                  100.0 * g.obtuse_fraction, g.min_angle_deg);
    }
  }
  CHECK(identical(gen::hemisphere(9, 4), gen::hemisphere(9, 4)));
  CHECK_FALSE(identical(gen::hemisphere(9, 4), gen::hemisphere(9, 5)));
}

TEST_CASE("generate: open cylinder is an outward annulus", "[generate]") {
  for (auto [around, along] : {std::pair<int, int>{3, 1}, {4, 3}, {64, 30}}) {
    INFO(around << " x " << along);
    const FlatMesh m = gen::open_cylinder(around, along, 8);
    CHECK(m.num_faces() == static_cast<std::size_t>(2 * around * along));
    CHECK(m.num_vertices() == static_cast<std::size_t>(around * (along + 1)));
    require_manifold(m, false);
    const TopologyReport t = topology(m);
    CHECK(t.boundary_loops == 2);
    CHECK(t.euler == 0);
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto nrm = face_normal(m, f), c = face_centroid(m, f);
      REQUIRE(nrm[0] * c[0] + nrm[1] * c[1] > 0.0);
    }
    const Geometry g = geometry(m);
    CHECK(g.min_area > 1e-12 * g.mean_edge * g.mean_edge);
    if (around == 64) {
      CHECK(g.obtuse_fraction > 0.2);
      std::printf("cylinder %dx%d: %zu triangles, obtuse %.1f%%, min angle %.2f deg\n", around, along,
                  m.num_faces(), 100.0 * g.obtuse_fraction, g.min_angle_deg);
    }
  }
  CHECK(identical(gen::open_cylinder(20, 7, 1), gen::open_cylinder(20, 7, 1)));
  CHECK_FALSE(identical(gen::open_cylinder(20, 7, 1), gen::open_cylinder(20, 7, 2)));
  CHECK_THROWS_AS(gen::open_cylinder(2, 5, 1), std::invalid_argument);
}

// Not run by default (hidden tag): `ninety_tests "[.perf]"`.
TEST_CASE("generate: marching cubes throughput at about a million triangles", "[.perf]") {
  const auto t0 = std::chrono::steady_clock::now();
  const FlatMesh m = gen::isosurface(gen::Shape::Sphere, 390, 1);
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  std::printf("marching cubes sphere res 390: %zu triangles in %.3f s\n", m.num_faces(), s);
  CHECK(m.num_faces() > 900000);
}

TEST_CASE("generate: punched holes open a closed sphere with ragged rims, the same per seed", "[generate]") {
  const FlatMesh sphere = gen::shape_by_triangle_count(gen::Shape::Sphere, 8000, 1);
  FlatMesh a = sphere, b = sphere, c = sphere;
  gen::punch_holes(a, 12, 30, 5);
  gen::punch_holes(b, 12, 30, 5);
  gen::punch_holes(c, 12, 30, 6);
  CHECK(a.faces == b.faces);
  CHECK(a.x == b.x);
  CHECK(a.faces != c.faces);
  const ninety::MeshStats s = ninety::compute_stats(a);
  CHECK(s.faces < sphere.num_faces());
  CHECK(s.faces >= sphere.num_faces() - 12 * 30);
  CHECK(s.boundary_loops > 0);
  CHECK(s.isolated_vertices == 0);
  FlatMesh none = sphere;
  gen::punch_holes(none, 0, 30, 5);
  CHECK(none.faces == sphere.faces);
  FlatMesh all = sphere;
  gen::punch_holes(all, 1, 1000000, 5);
  CHECK(all.num_faces() == 1);
}

TEST_CASE("generate: machined parts are closed outward prisms whose creases stay exact under jitter",
          "[generate]") {
  struct Part {
    const char* name;
    FlatMesh mesh;
    double volume;
  };
  const double bevel = 0.2;
  for (Part part : {Part{"bevelled box", gen::bevelled_box(bevel), 8.0 - 4 * bevel * bevel},
                    Part{"capped cylinder", gen::capped_cylinder(48), 48 * std::sin(2 * kPi / 48)}}) {
    INFO(part.name);
    FlatMesh m = gen::subdivide_midpoint(part.mesh, 2);
    require_manifold(m, true);
    CHECK(topology(m).euler == 2);
    CHECK(geometry(m).signed_volume == Approx(part.volume).epsilon(1e-12));
    // Jittered within the faces: every vertex stays on the part's surface,
    // so its volume is kept and the creases' vertices do not move.
    const FlatMesh before = m;
    gen::jitter_vertices(m, 0.3, 9, true);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.num_vertices(); ++v)
      moved += m.x[v] != before.x[v] || m.y[v] != before.y[v] || m.z[v] != before.z[v];
    CHECK(moved > m.num_vertices() / 4);
    CHECK(geometry(m).signed_volume == Approx(part.volume).epsilon(1e-12));
    require_manifold(m, true);
  }
}
