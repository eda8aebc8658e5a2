// Shaking: random non-worsening relocations of the vertices around a bad
// triangle that resisted every operator. Each move keeps the quality contract
// (no new obtuse triangle, no angle below the floor, the largest angle not
// up), so the mesh never gets worse, while the configuration around the
// triangle changes and the operators get a fresh chance.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/operator.h"
#include "mesh/vertex_rings.h"

namespace ninety {

int shake_neighbourhood(OperatorContext& ctx, int32_t t, int rings, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  if (!mesh.face_alive(t)) return 0;
  // The triangle's vertices and those within `rings` edges, in a fixed order.
  std::vector<int32_t> vertices{mesh.V[3 * t], mesh.V[3 * t + 1], mesh.V[3 * t + 2]};
  walk_rings(mesh, vertices, rings, RingSteps::NextOnly);
  if (rings > 0) std::sort(vertices.begin(), vertices.end());  // rings 0: the triangle's order
  int moved = 0;
  for (int32_t v : vertices) {
    if (!mesh.vertex_alive(v) || mesh.is_boundary_or_pinned(v)) continue;
    // Aim at a random point around the vertex; the nearest acceptable wins.
    const Vec3 p = position(mesh, v);
    std::vector<int32_t> corners_v;
    mesh.corners_around(v, corners_v);
    double reach = 0;
    for (int32_t c : corners_v) reach = std::max(reach, norm(position(mesh, mesh.V[CornerMesh::next(c)]) - p));
    const Vec3 target = p + (0.5 * reach) * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    Preference prefer = [&](Vec3 q) { return -norm(q - target); };
    // Half of the moves go to the vertex's best position instead (fewest
    // obtuse, then the smallest largest angle, then the largest smallest
    // angle, in its star): survivors often sit a fraction of a degree from
    // feasible, which such a move can close and a random one mostly does not.
    const bool best = rng.uniform() < 0.5;
    if (relocate_vertex(ctx, v, AcceptMode::NonWorsening, rng, best ? Preference() : prefer)) ++moved;
  }
  return moved;
}

}  // namespace ninety
