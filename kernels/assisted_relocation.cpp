// Assisted relocation: a vertex of a resisting bad triangle is relocated
// after one of its neighbours has first moved a little. Survivors on
// marching-cubes meshes sit in rigid, nearly right-angled neighbourhoods where
// the best position of the vertex alone still leaves an angle of 90.3-91
// degrees: no single-vertex move can fix them, but a small move of a ring
// vertex can open the room the vertex needs. The pair is kept only when the
// bad triangles of the two stars strictly drop; otherwise both positions are
// restored, so a failed attempt leaves the mesh exactly as it was. Every
// triangle either move can touch lies within two edges of the vertex, so the
// count over those is the mesh's count.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/operator.h"
#include "mesh/vertex_rings.h"

namespace ninety {

namespace {

void set_position(CornerMesh& mesh, int32_t v, Vec3 p) {
  mesh.x[v] = p.x;
  mesh.y[v] = p.y;
  mesh.z[v] = p.z;
}

}  // namespace

void faces_near_vertex(const CornerMesh& mesh, int32_t v, std::vector<int32_t>& out) {
  std::vector<int32_t> ring{v}, star;
  walk_rings(mesh, ring, 2, RingSteps::Both);
  std::sort(ring.begin(), ring.end());
  out.clear();
  for (int32_t u : ring) {
    vertex_star(mesh, u, star);
    out.insert(out.end(), star.begin(), star.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

int32_t bad_among(const CornerMesh& mesh, const std::vector<int32_t>& faces, double cos_bad) {
  int32_t n = 0;
  for (int32_t t : faces)
    n += is_bad_triangle(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                         position(mesh, mesh.V[3 * t + 2]), cos_bad);
  return n;
}

bool assist_vertex(OperatorContext& ctx, int32_t v, const std::vector<int32_t>& watched, int32_t bad_before,
                   int tries_per_neighbour, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  const double cos_bad = cos_degrees(ctx.bounds.max_angle);
  std::vector<int32_t> corners, corners_r;
  mesh.corners_around(v, corners);
  const Vec3 pv = position(mesh, v);
  for (int32_t k : corners) {
    const int32_t r = mesh.V[CornerMesh::next(k)];
    if (mesh.is_boundary_or_pinned(r)) continue;
    const Vec3 pr = position(mesh, r);
    // Random moves of r, from a tenth of its mean edge up to a half: the
    // room v needs may be small, or r may sit far too close to v.
    double reach = 0;
    mesh.corners_around(r, corners_r);
    for (int32_t c : corners_r) reach += norm(position(mesh, mesh.V[CornerMesh::next(c)]) - pr);
    reach /= static_cast<double>(corners_r.size());
    for (int attempt = 0; attempt < tries_per_neighbour; ++attempt) {
      const double scale = reach * (0.1 + 0.4 * attempt / std::max(1, tries_per_neighbour - 1));
      const Vec3 target = pr + (2.0 * scale) * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
      Preference prefer = [&](Vec3 q) { return -norm(q - target); };
      if (!relocate_vertex(ctx, r, AcceptMode::NonWorsening, rng, prefer)) continue;
      if (relocate_vertex(ctx, v, AcceptMode::Strict, rng) && bad_among(mesh, watched, cos_bad) < bad_before)
        return true;
      set_position(mesh, v, pv);
      set_position(mesh, r, pr);
    }
  }
  return false;
}

bool assisted_relocation(OperatorContext& ctx, int32_t t, int tries_per_neighbour, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  const double cos_bad = cos_degrees(ctx.bounds.max_angle);
  std::vector<int32_t> watched;
  for (const int32_t v : vertices_worst_first(mesh, t)) {
    if (mesh.is_boundary_or_pinned(v)) continue;
    faces_near_vertex(mesh, v, watched);
    if (assist_vertex(ctx, v, watched, bad_among(mesh, watched, cos_bad), tries_per_neighbour, rng)) return true;
  }
  return false;
}

}  // namespace ninety
