// Edge flips, and the relocation that first raises the vertex's valence by
// one flip. On flat parts of a surface a vertex with four neighbours can only
// be non-obtuse when its four apex angles are exactly right (they sum to 360
// degrees), and one with three never can; nor can a vertex with two
// triangles on a straight stretch of boundary. No resample of such a vertex
// succeeds, and marching-cubes meshes are full of them. Flipping an edge of
// the vertex's link gives it a fifth neighbour, and the relocation then
// decides. The flip alone is only kept when the whole change commits.
//
// flip_fixes is the other use: where the edge across a bad triangle's
// largest angle can be flipped into two triangles inside the bounds, that
// alone fixes it, for a microsecond instead of a relocation's darts. On
// subdivided scans and Delaunay-like meshes it is most of the fixes.
#include <algorithm>
#include <array>
#include <cmath>

#include "kernels/edge_flip.h"
#include "kernels/operator.h"

namespace ninety {

void undo_flip(CornerMesh& mesh, const FlipRecord& r) {
  r.rows.restore(mesh, r.t1, r.t2);
  // The outside corners pointed at the old corners again.
  for (int k = 0; k < 6; ++k) {
    const int32_t corner = k < 3 ? 3 * r.t1 + k : 3 * r.t2 + k - 3;
    if (r.rows.O[k] >= 0) mesh.O[r.rows.O[k]] = corner;
  }
  for (int k = 0; k < 4; ++k) mesh.vertex_corner[r.vertices[k]] = r.vertex_corner[k];
}

namespace {
Vec3 unit_normal(Vec3 a, Vec3 b, Vec3 c) { return normalized(cross(b - a, c - a)); }
}  // namespace

bool flip_edge(CornerMesh& mesh, int32_t c, const AngleBounds& bounds, FlipRecord& record) {
  const int32_t oc = mesh.O[c];
  if (oc < 0) return false;
  const int32_t t1 = CornerMesh::face_of(c), t2 = CornerMesh::face_of(oc);
  const int32_t w = mesh.V[c], a = mesh.V[CornerMesh::next(c)], b = mesh.V[CornerMesh::prev(c)], d = mesh.V[oc];
  if (w == d) return false;
  // A seam of the repair or a feature edge stays.
  if (mesh.edge_is_kept(a, b)) return false;
  if (mesh.joined(w, d)) return false;
  // Nor may a new edge join two copies the repair will weld: another sheet
  // may hold the same edge, which would come out non-manifold.
  if (mesh.pinned_by_repair(w) && mesh.pinned_by_repair(d)) return false;
  for (int32_t v : {a, b}) {
    const int32_t least = mesh.is_boundary_vertex(v) ? 2 : 3;
    if (mesh.valence(v) - 1 < least) return false;
  }
  const Vec3 pw = position(mesh, w), pa = position(mesh, a), pb = position(mesh, b), pd = position(mesh, d);
  const Vec3 n1 = unit_normal(pw, pa, pb), n2 = unit_normal(pd, pb, pa);
  const Vec3 m1 = unit_normal(pw, pa, pd), m2 = unit_normal(pd, pb, pw);
  for (const Vec3& m : {m1, m2})
    if (!(dot(m, n1) >= bounds.cos_fold && dot(m, n2) >= bounds.cos_fold)) return false;

  record.t1 = t1;
  record.t2 = t2;
  record.rows.save(mesh, t1, t2);
  record.vertices = {w, a, b, d};
  for (int k = 0; k < 4; ++k) record.vertex_corner[k] = mesh.vertex_corner[record.vertices[k]];
  // The corners outside the quad, across its edges w-a, a-d, d-b, b-w.
  const int32_t out_wa = mesh.O[CornerMesh::prev(c)], out_bw = mesh.O[CornerMesh::next(c)];
  const int32_t out_ad = mesh.O[CornerMesh::next(oc)], out_db = mesh.O[CornerMesh::prev(oc)];
  record.outside = {out_wa, out_ad, out_db, out_bw};

  auto set = [&](int32_t corner, int32_t vertex, int32_t opposite) {
    mesh.V[corner] = vertex;
    mesh.O[corner] = opposite;
    if (opposite >= 0) mesh.O[opposite] = corner;
  };
  set(3 * t1, w, out_ad);
  set(3 * t1 + 1, a, 3 * t2 + 1);
  set(3 * t1 + 2, d, out_wa);
  set(3 * t2, d, out_bw);
  set(3 * t2 + 1, b, 3 * t1 + 1);
  set(3 * t2 + 2, w, out_db);
  // Each vertex keeps an incident corner; a boundary vertex the one that
  // corners_around expects is found from any corner, so any will do.
  mesh.vertex_corner[w] = 3 * t1;
  mesh.vertex_corner[a] = 3 * t1 + 1;
  mesh.vertex_corner[d] = 3 * t2;
  mesh.vertex_corner[b] = 3 * t2 + 1;
  return true;
}

bool flip_then_relocate(OperatorContext& ctx, int32_t t, RandomStream& rng, int assist_tries) {
  CornerMesh& mesh = ctx.mesh;
  const double cos_bad = cos_degrees(ctx.bounds.max_angle);
  std::vector<int32_t> watched;
  for (const int32_t v : vertices_worst_first(mesh, t)) {
    // A boundary vertex too: on a straight boundary a vertex with two
    // triangles needs both apex angles exactly right.
    // Each edge of v's link, in the order of v's corners.
    std::vector<int32_t> corners;
    mesh.corners_around(v, corners);
    // Flips keep the triangle slots, so the triangles near v before the
    // flip are every one the flip and the moves after it can change.
    // The assisted variant only for the rigid vertices this is about (four
    // triangles inside, two on a boundary): it costs dozens of relocations.
    const bool assist = assist_tries > 0 && static_cast<int>(corners.size()) <= (mesh.is_boundary_vertex(v) ? 2 : 4);
    int32_t bad_before = 0;
    if (assist) {
      faces_near_vertex(mesh, v, watched);
      bad_before = bad_among(mesh, watched, cos_bad);
    }
    for (int32_t k : corners) {
      FlipRecord record;
      if (!flip_edge(mesh, k, ctx.bounds, record)) continue;
      if (relocate_vertex(ctx, v, AcceptMode::Strict, rng) ||
          (assist && assist_vertex(ctx, v, watched, bad_before, assist_tries, rng))) {
        if (ctx.slots) ctx.slots->mark_edited();
        return true;
      }
      undo_flip(mesh, record);
    }
  }
  return false;
}


bool flip_fixes(OperatorContext& ctx, int32_t t) {
  CornerMesh& mesh = ctx.mesh;
  const int32_t c = largest_angle_corner(mesh, t);
  const int32_t oc = mesh.O[c];
  if (oc < 0) return false;
  // The quad's outside triangles and how each met the old triangle on its edge.
  const int32_t quad_edges[4] = {CornerMesh::prev(c), CornerMesh::next(c), CornerMesh::next(oc), CornerMesh::prev(oc)};
  Vec3 outer[4];
  double old_crease[4];
  int32_t outside[4];
  for (int k = 0; k < 4; ++k) {
    outside[k] = mesh.O[quad_edges[k]];
    if (outside[k] < 0) continue;
    outer[k] = face_normal(mesh, CornerMesh::face_of(outside[k]));
    old_crease[k] = dot(face_normal(mesh, CornerMesh::face_of(quad_edges[k])), outer[k]);
  }
  // The cosine of the old pair's smallest angle.
  double old_smallest = -1.0;
  for (int32_t f : {CornerMesh::face_of(c), CornerMesh::face_of(oc)})
    for (int k = 0; k < 3; ++k) old_smallest = std::max(old_smallest, corner_cosine(mesh, 3 * f + k));
  FlipRecord record;
  if (!flip_edge(mesh, c, ctx.bounds, record)) return false;
  bool good = true;
  for (int32_t f : {record.t1, record.t2}) {
    for (int k = 0; k < 3 && good; ++k) {
      const double cosine = corner_cosine(mesh, 3 * f + k);
      good = cosine >= ctx.bounds.cos_max && cosine <= ctx.bounds.cos_min && cosine <= old_smallest;
    }
  }
  // No crease sharper than the bound, or than it was.
  for (int k = 0; k < 4 && good; ++k) {
    if (outside[k] < 0) continue;
    const int32_t inside = mesh.O[outside[k]];  // the new triangle on that edge
    good = dot(face_normal(mesh, CornerMesh::face_of(inside)), outer[k]) >= std::min(old_crease[k], ctx.bounds.cos_crease);
  }
  if (!good) {
    undo_flip(mesh, record);
    return false;
  }
  if (ctx.slots) ctx.slots->mark_edited();
  return true;
}

}  // namespace ninety
