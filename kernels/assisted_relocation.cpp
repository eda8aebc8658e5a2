// Assisted relocation: a vertex of a resisting bad triangle is relocated
// after one of its neighbours has first moved a little. Survivors on
// marching-cubes meshes sit in rigid, nearly right-angled neighbourhoods where
// the best position of the vertex alone still leaves an angle of 90.3-91
// degrees: no single-vertex move can fix them, but a small move of a ring
// vertex can open the room the vertex needs. The pair is kept only when the
// bad triangles of the two stars strictly drop; otherwise both positions are
// restored, so a failed attempt leaves the mesh exactly as it was.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/operator.h"

namespace ninety {

namespace {

// The bad triangles among `faces` and their largest angle.
int32_t bad_among(const CornerMesh& mesh, const std::vector<int32_t>& faces, double cos_bad) {
  int32_t n = 0;
  for (int32_t t : faces)
    n += is_bad_triangle(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                         position(mesh, mesh.V[3 * t + 2]), cos_bad);
  return n;
}

void set_position(CornerMesh& mesh, int32_t v, Vec3 p) {
  mesh.x[v] = p.x;
  mesh.y[v] = p.y;
  mesh.z[v] = p.z;
}

}  // namespace

bool assisted_relocation(OperatorContext& ctx, int32_t t, int tries_per_neighbour, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  const double cos_bad = cos_degrees(ctx.bounds.max_angle);
  const int32_t first = largest_angle_corner(mesh, t);
  std::vector<int32_t> corners, star_v, star_r, both;
  for (int32_t corner : {first, CornerMesh::next(first), CornerMesh::prev(first)}) {
    const int32_t v = mesh.V[corner];
    if (mesh.is_boundary_vertex(v)) continue;
    vertex_star(mesh, v, star_v);
    mesh.corners_around(v, corners);
    for (int32_t k : corners) {
      const int32_t r = mesh.V[CornerMesh::next(k)];
      if (mesh.is_boundary_vertex(r)) continue;
      vertex_star(mesh, r, star_r);
      both = star_v;
      both.insert(both.end(), star_r.begin(), star_r.end());
      std::sort(both.begin(), both.end());
      both.erase(std::unique(both.begin(), both.end()), both.end());
      const int32_t bad_before = bad_among(mesh, both, cos_bad);
      const Vec3 pr = position(mesh, r), pv = position(mesh, v);
      // Small random moves of r: a quarter of its shortest edge at most.
      double reach = std::numeric_limits<double>::infinity();
      std::vector<int32_t> corners_r;
      mesh.corners_around(r, corners_r);
      for (int32_t c : corners_r) reach = std::min(reach, norm(position(mesh, mesh.V[CornerMesh::next(c)]) - pr));
      for (int attempt = 0; attempt < tries_per_neighbour; ++attempt) {
        const Vec3 target = pr + (0.5 * reach) * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
        Preference prefer = [&](Vec3 q) { return -norm(q - target); };
        if (!relocate_vertex(ctx, r, AcceptMode::NonWorsening, rng, prefer)) continue;
        if (relocate_vertex(ctx, v, AcceptMode::Strict, rng) && bad_among(mesh, both, cos_bad) < bad_before)
          return true;
        set_position(mesh, v, pv);
        set_position(mesh, r, pr);
      }
    }
  }
  return false;
}

}  // namespace ninety
