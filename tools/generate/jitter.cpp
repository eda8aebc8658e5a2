// Flip-safe tangential jitter; see jitter.h.
#include "generate/jitter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "generate/rng.h"
#include "mesh/degrees.h"

namespace ninety::generate {

namespace {

struct V3 {
  double x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }

}  // namespace

void jitter_vertices(FlatMesh& mesh, double amplitude, uint64_t seed, bool flat_stars_only) {
  if (!(amplitude >= 0.0) || !std::isfinite(amplitude))
    throw std::invalid_argument("jitter_vertices: amplitude must be finite and >= 0");
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (mesh.y.size() != nv || mesh.z.size() != nv || mesh.faces.size() % 3 != 0)
    throw std::invalid_argument("jitter_vertices: malformed mesh arrays");
  if (mesh.faces.size() > std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument("jitter_vertices: too many faces");
  for (int32_t v : mesh.faces) {
    if (v < 0 || static_cast<std::size_t>(v) >= nv)
      throw std::invalid_argument("jitter_vertices: face index out of range");
  }
  if (nf == 0 || amplitude == 0.0) return;

  auto pos = [&](int32_t v) { return V3{mesh.x[v], mesh.y[v], mesh.z[v]}; };

  // Vertex -> incident faces (CSR).
  std::vector<uint32_t> begin(nv + 1, 0);
  for (int32_t v : mesh.faces) ++begin[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < nv; ++v) begin[v + 1] += begin[v];
  std::vector<uint32_t> incident(mesh.faces.size());
  {
    std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::size_t c = 0; c < mesh.faces.size(); ++c)
      incident[fill[mesh.faces[c]]++] = static_cast<uint32_t>(c / 3);
  }

  double edge_sum = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) edge_sum += norm(pos(mesh.faces[3 * f + k]) - pos(mesh.faces[3 * f + (k + 1) % 3]));
  }
  const double mean_edge = edge_sum / (3.0 * static_cast<double>(nf));
  const double radius = amplitude * mean_edge;
  const double min_cross = 2e-10 * mean_edge * mean_edge;  // twice the area floor

  Rng rng(seed);
  std::vector<int32_t> ring;
  std::vector<V3> old_cross;
  for (std::size_t v = 0; v < nv; ++v) {
    // Draw for every vertex so the sequence does not depend on which move.
    const double r = radius * std::sqrt(rng.u01());
    const double theta = 2.0 * kPi * rng.u01();
    const uint32_t f0 = begin[v], f1 = begin[v + 1];
    if (f0 == f1) continue;

    // Interior test: every neighbour is shared by exactly two incident faces.
    ring.clear();
    for (uint32_t i = f0; i < f1; ++i) {
      const int32_t* t = &mesh.faces[3 * static_cast<std::size_t>(incident[i])];
      for (int k = 0; k < 3; ++k) {
        if (static_cast<std::size_t>(t[k]) != v) ring.push_back(t[k]);
      }
    }
    std::sort(ring.begin(), ring.end());
    bool interior = ring.size() % 2 == 0;
    for (std::size_t i = 0; interior && i < ring.size(); i += 2) {
      interior = ring[i] == ring[i + 1] && (i + 2 == ring.size() || ring[i + 2] != ring[i]);
    }
    if (!interior) continue;

    old_cross.clear();
    V3 normal{0, 0, 0};
    for (uint32_t i = f0; i < f1; ++i) {
      const int32_t* t = &mesh.faces[3 * static_cast<std::size_t>(incident[i])];
      const V3 c = cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
      old_cross.push_back(c);
      normal = normal + c;
    }
    const double nlen = norm(normal);
    if (!(nlen > 0.0)) continue;
    normal = (1.0 / nlen) * normal;
    if (flat_stars_only &&
        !std::all_of(old_cross.begin(), old_cross.end(), [&](V3 c) { return dot(c, normal) >= (1 - 1e-12) * norm(c); }))
      continue;
    // Orthonormal tangent basis (u, w) of the plane orthogonal to `normal`.
    const V3 helper = std::fabs(normal.x) < 0.6 ? V3{1, 0, 0} : V3{0, 1, 0};
    V3 u = cross(normal, helper);
    u = (1.0 / norm(u)) * u;
    const V3 w = cross(normal, u);
    V3 step = (r * std::cos(theta)) * u + (r * std::sin(theta)) * w;

    const V3 origin = pos(static_cast<int32_t>(v));
    for (int attempt = 0; attempt < 4; ++attempt, step = 0.5 * step) {
      const V3 moved = origin + step;
      bool ok = true;
      for (uint32_t i = f0; ok && i < f1; ++i) {
        const int32_t* t = &mesh.faces[3 * static_cast<std::size_t>(incident[i])];
        V3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::size_t>(t[k]) == v ? moved : pos(t[k]);
        const V3 c = cross(p[1] - p[0], p[2] - p[0]);
        const V3 before = old_cross[i - f0];
        const double len = norm(c), len_before = norm(before);
        ok = len >= min_cross && len >= 0.25 * len_before && dot(c, normal) > 0.0 &&
             dot(c, before) > 0.5 * len * len_before;
      }
      if (ok) {
        mesh.x[v] = moved.x;
        mesh.y[v] = moved.y;
        mesh.z[v] = moved.z;
        break;
      }
    }
  }
}

}  // namespace ninety::generate
