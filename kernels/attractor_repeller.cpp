// Attractor ejection and repeller injection: before the ejection (injection)
// resample, the void's ring vertices are pulled toward (pushed away from) the
// void's centre, closing a void too wide for a sample (opening one too
// tight). Each pull is itself a relocation that makes nothing worse, and the
// pulls often fix bad triangles of the ring other than the one tried: when
// they leave fewer bad triangles around the ring, they are kept and the
// attempt succeeds without the resample (on marching-cubes meshes that is
// about 12% less time to the same end). Otherwise, when the final resample
// fails, the pulls are undone, so a failed operator leaves the mesh exactly
// as it was.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/operator.h"

namespace ninety {

namespace {

bool still_bad(const CornerMesh& mesh, int32_t t, double cos_max) {
  if (!mesh.face_alive(t)) return false;
  return is_bad_triangle(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]),
                         position(mesh, mesh.V[3 * t + 2]), cos_max);
}

struct SavedPosition {
  int32_t vertex;
  Vec3 position;
};

void restore(CornerMesh& mesh, const std::vector<SavedPosition>& saved) {
  for (auto it = saved.rbegin(); it != saved.rend(); ++it) {
    mesh.x[it->vertex] = it->position.x;
    mesh.y[it->vertex] = it->position.y;
    mesh.z[it->vertex] = it->position.z;
  }
}

// The fallback's darts go first to the surface near the vertex: most of
// the moves it finds are short (about 65% under 0.15 of the vertex's
// distance to the centre), and darts over the whole star find them about
// once in a hundred.
constexpr double kNearFirst = 0.2;

// Moves each interior ring vertex toward (`toward` > 0) or away from the
// centre by a non-worsening move, aiming at `toward` of the distance: the
// farthest of a few steps straight toward that point (pull_vertex), and, once
// the triangle's effort has escalated to wide voids (ctx.wide_voids, effort
// 2 and up), a dart-thrown relocation where no step works. Below that the
// fallback cost more than it fixed: a ring is a dozen relocations an attempt,
// most of them for a void that is then not used; without the fallback at
// any effort a triangle can stay for good (see docs/benchmarks.md,
// "Why the code is as it is", ring fallback). Returns the old positions of
// the vertices that moved.
std::vector<SavedPosition> move_ring(OperatorContext& ctx, const VoidRegion& region, double toward,
                                     RandomStream& rng) {
  std::vector<SavedPosition> saved;
  CornerMesh& mesh = ctx.mesh;
  Vec3 center;
  for (int32_t b : region.ring) center = center + position(mesh, b);
  center = (1.0 / static_cast<double>(region.ring.size())) * center;
  for (int32_t b : region.ring) {
    if (mesh.is_boundary_or_pinned(b)) continue;
    const Vec3 pb = position(mesh, b);
    const double old_d = norm(pb - center);
    const Vec3 target = pb + toward * (center - pb);
    Preference prefer = [&](Vec3 p) {
      const double d = norm(p - center);
      if (toward > 0 ? d >= old_d : d <= old_d) return -std::numeric_limits<double>::infinity();
      return -norm(p - target);
    };
    if (pull_vertex(ctx, b, target, prefer) ||
        (ctx.wide_voids && relocate_vertex(ctx, b, AcceptMode::NonWorsening, rng, prefer, kNearFirst)))
      saved.push_back({b, pb});
  }
  return saved;
}

// The faces with a vertex on the ring: the only ones the pulls change (they
// move vertices only, so this set stays the same and alive), so fewer bad
// among them (bad_among) after the pulls is fewer in the whole mesh.
void faces_around_ring(const CornerMesh& mesh, const VoidRegion& region, std::vector<int32_t>& faces) {
  thread_local std::vector<int32_t> corners;
  faces.clear();
  for (int32_t b : region.ring) {
    mesh.corners_around(b, corners);
    for (int32_t c : corners) faces.push_back(CornerMesh::face_of(c));
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

// Pulls the ring (move_ring), then keeps the pulls if they fixed t or left
// fewer bad triangles around the ring, else tries `resample` and undoes the
// pulls if that fails too.
template <class Resample>
bool pull_ring_then(OperatorContext& ctx, int32_t t, const VoidRegion& region, double toward, RandomStream& rng,
                    const Resample& resample) {
  CornerMesh& mesh = ctx.mesh;
  thread_local std::vector<int32_t> around;
  faces_around_ring(mesh, region, around);
  const int32_t bad_before = bad_among(mesh, around, ctx.bounds.cos_max);
  const auto saved = move_ring(ctx, region, toward, rng);
  if (saved.empty()) return false;
  if (!still_bad(mesh, t, ctx.bounds.cos_max)) return true;
  if (bad_among(mesh, around, ctx.bounds.cos_max) < bad_before) return true;
  if (resample()) return true;
  restore(mesh, saved);
  return false;
}

}  // namespace

bool attractor_eject(OperatorContext& ctx, int32_t t, int32_t u, int32_t v, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  if (mesh.is_boundary_or_pinned(u) || mesh.is_boundary_or_pinned(v)) return false;
  std::vector<int32_t> faces;
  edge_star(mesh, u, v, faces);
  VoidRegion region;
  if (!build_closed_void(mesh, faces, region) || region.interior.size() != 2) return false;
  return pull_ring_then(ctx, t, region, 0.5, rng, [&] { return eject_edge(ctx, u, v, ctx.mode, rng); });
}

bool repeller_inject(OperatorContext& ctx, int32_t t, const std::vector<int32_t>& faces, RandomStream& rng) {
  VoidRegion region;
  if (!build_closed_void(ctx.mesh, faces, region) || !region.interior.empty()) return false;
  return pull_ring_then(ctx, t, region, -0.3, rng, [&] { return inject_into(ctx, faces, ctx.mode, rng); });
}

}  // namespace ninety
