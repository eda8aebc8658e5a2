// Boundary vertex removal: a mesh-boundary vertex with only two triangles, on
// a nearly straight stretch of boundary, is removed and its two triangles
// become one. Such a vertex can only be non-obtuse when both its angles are
// exactly right (they sum to 180 degrees on a straight boundary), so no
// sliding of it succeeds; taking it out is the ejection of the boundary.
// The boundary keeps its polyline: the two neighbours stay where they are,
// and the vertex lay on the straight segment between them.
#include <cmath>

#include "kernels/boundary_removal.h"
#include "mesh/degrees.h"

namespace ninety {

namespace {
// The largest turn of the boundary at the vertex that still counts as straight.
constexpr double kStraightTurn = 5.0;

// The checks of the merged triangle (r0, r1, r2): within the bounds, facing
// like the two it replaces.
bool merged_triangle_fits(const CornerMesh& mesh, const VoidRegion& fan, const AngleBounds& bounds) {
  const Vec3 p0 = position(mesh, fan.ring[0]), p1 = position(mesh, fan.ring[1]), p2 = position(mesh, fan.ring[2]);
  double angles[3];
  triangle_angles(p0, p1, p2, angles);
  for (double a : angles)
    if (a > bounds.max_angle - bounds.margin || a < bounds.min_angle + bounds.margin) return false;
  const Vec3 n = normalized(cross(p1 - p0, p2 - p0));
  for (const Vec3& old : fan.inner_normal)
    if (!(dot(n, old) >= bounds.cos_fold)) return false;
  return true;
}

}  // namespace

bool remove_boundary_vertex_on_trial(CornerMesh& mesh, int32_t v, BoundaryRemovalRecord& record) {
  VoidRegion fan;
  // A pinned vertex (a seam end or a split copy of the repair) never goes.
  if (mesh.is_pinned(v) || !mesh.is_boundary_vertex(v) || !build_boundary_fan(mesh, v, fan) || fan.faces.size() != 2) return false;
  const int32_t r0 = fan.ring[0], r1 = fan.ring[1], r2 = fan.ring[2];
  const Vec3 pv = position(mesh, v), p0 = position(mesh, r0), p2 = position(mesh, r2);
  if (dot(normalized(pv - p2), normalized(p0 - pv)) < std::cos(kStraightTurn * kRadiansPerDegree)) return false;
  if (!mesh.is_boundary_vertex(r1) && mesh.valence(r1) - 1 < 3) return false;
  if (mesh.joined(r0, r2)) return false;
  record.vertex = v;
  // The second slot, where the committed removal has always put the merged
  // triangle (its two slots freed, then the last one taken again).
  record.kept = fan.faces[1];
  record.gone = fan.faces[0];
  record.rows.save(mesh, record.kept, record.gone);
  record.across = {fan.outside[0], fan.outside[1]};
  for (int k = 0; k < 2; ++k) record.across_O[k] = record.across[k] >= 0 ? mesh.O[record.across[k]] : -1;
  record.ring = {r0, r1, r2};
  for (int k = 0; k < 3; ++k) record.ring_corner[k] = mesh.vertex_corner[record.ring[k]];
  record.vertex_corner = mesh.vertex_corner[v];
  record.old_normal = {fan.inner_normal[0], fan.inner_normal[1]};
  // The fan is (r0, r1, v), (r1, r2, v); the merged triangle (r0, r1, r2).
  const int32_t t = record.kept, across_01 = fan.outside[0], across_12 = fan.outside[1];
  mesh.clear_face(record.gone);
  mesh.clear_vertex(v);
  mesh.V[3 * t] = r0;
  mesh.V[3 * t + 1] = r1;
  mesh.V[3 * t + 2] = r2;
  mesh.O[3 * t] = across_12;  // faces r1 -> r2
  mesh.O[3 * t + 1] = -1;     // faces r2 -> r0: the boundary
  mesh.O[3 * t + 2] = across_01;
  if (across_12 >= 0) mesh.O[across_12] = 3 * t;
  if (across_01 >= 0) mesh.O[across_01] = 3 * t + 2;
  mesh.vertex_corner[r0] = 3 * t;
  mesh.vertex_corner[r1] = 3 * t + 1;
  mesh.vertex_corner[r2] = 3 * t + 2;
  return true;
}

void undo_boundary_removal(CornerMesh& mesh, const BoundaryRemovalRecord& record) {
  record.rows.restore(mesh, record.kept, record.gone);
  for (int k = 0; k < 2; ++k)
    if (record.across[k] >= 0) mesh.O[record.across[k]] = record.across_O[k];
  for (int k = 0; k < 3; ++k) mesh.vertex_corner[record.ring[k]] = record.ring_corner[k];
  mesh.vertex_corner[record.vertex] = record.vertex_corner;
}

bool boundary_removal_faces_like_before(const CornerMesh& mesh, const BoundaryRemovalRecord& record, double cos_fold) {
  const int32_t t = record.kept;
  const Vec3 p0 = position(mesh, mesh.V[3 * t]), p1 = position(mesh, mesh.V[3 * t + 1]), p2 = position(mesh, mesh.V[3 * t + 2]);
  const Vec3 n = normalized(cross(p1 - p0, p2 - p0));
  for (const Vec3& old : record.old_normal)
    if (!(dot(n, old) >= cos_fold)) return false;
  return true;
}

void commit_boundary_removal(OperatorContext& ctx, const BoundaryRemovalRecord& record) {
  SlotAllocator serial(ctx.mesh);
  SlotAllocator& slots = ctx.slots ? *ctx.slots : serial;
  slots.release_face(record.gone);
  slots.release_vertex(record.vertex);
  if (static_cast<std::size_t>(record.vertex) < ctx.boundary.segment_of_vertex.size())
    ctx.boundary.segment_of_vertex[record.vertex] = -1;
}

bool remove_boundary_vertex(OperatorContext& ctx, int32_t v, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  VoidRegion fan;
  if (mesh.is_pinned(v)) return false;  // a seam end or split copy never goes
  if (!build_boundary_fan(mesh, v, fan) || fan.faces.size() != 2) return false;
  // The fan is (r0, r1, v), (r1, r2, v); the boundary runs r2 -> v -> r0.
  const int32_t r0 = fan.ring[0], r1 = fan.ring[1], r2 = fan.ring[2];
  const Vec3 pv = position(mesh, v), p0 = position(mesh, r0), p2 = position(mesh, r2);
  if (dot(normalized(pv - p2), normalized(p0 - pv)) < std::cos(kStraightTurn * kRadiansPerDegree)) return false;
  // r1 loses a triangle; the edge r2 -> r0 must not exist yet.
  const bool r1_inside = !mesh.is_boundary_vertex(r1);
  if (r1_inside && mesh.valence(r1) - 1 < 3) return false;
  if (mesh.joined(r0, r2)) return false;
  if (!merged_triangle_fits(mesh, fan, ctx.bounds)) {
    // Usually r1 sits too close to the boundary for the merged triangle:
    // move it (without making anything worse) toward the apex of a
    // right-angle-free triangle over r0 r2, then look again. Moving r1
    // reads three rings out: only with the wide voids, whose patches the
    // engine makes that large.
    if (!r1_inside || !ctx.wide_voids) return false;
    const Vec3 p1 = position(mesh, r1), mid = 0.5 * (p0 + p2);
    const Vec3 up = normalized(p1 - mid - dot(p1 - mid, normalized(p2 - p0)) * normalized(p2 - p0));
    const Vec3 target = mid + (0.7 * norm(p2 - p0)) * up;
    Preference prefer = [&](Vec3 q) { return -norm(q - target); };
    if (!relocate_vertex(ctx, r1, AcceptMode::NonWorsening, rng, prefer)) return false;
    if (!merged_triangle_fits(mesh, fan, ctx.bounds)) {
      mesh.x[r1] = p1.x;
      mesh.y[r1] = p1.y;
      mesh.z[r1] = p1.z;
      return false;
    }
  }

  BoundaryRemovalRecord removal;
  // The same checks as above, all passed (moving r1 changes none of them).
  if (!remove_boundary_vertex_on_trial(mesh, v, removal)) return false;
  commit_boundary_removal(ctx, removal);
  return true;
}

}  // namespace ninety
