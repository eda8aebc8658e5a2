// Valence transfer: a rigid vertex gets a triangle from further away, by two
// edge flips, and the interior vertices around it then move jointly.
//
// Why: a vertex with two triangles on a straight stretch of boundary can
// only be non-obtuse when both its angles are exactly right (they sum to 180
// degrees), a flat interior vertex with four triangles only when all four
// are (they sum to 360); with the written-file margin, never. The ways out
// each take a triangle from a neighbour: a flip of an edge of the vertex's
// link (flip-then-relocate) takes one from both ends of that edge, and the
// removal of a two-triangle boundary vertex takes one from its inner
// neighbour. When that neighbour has none to spare it becomes rigid in turn.
// This is where the last survivors of planar meshes with holes sit: a
// two-triangle boundary vertex whose inner neighbour has five triangles, one
// boundary neighbour with three; every flip or removal leaves a flat
// four-valent vertex, so no move of one vertex, or of several with the
// topology as it is, can succeed.
//
// How: flip an edge of the rigid vertex's link whose ends can lose a
// triangle, or of which one or both ends (vertices of the bad triangle, the
// "needy" ones) then become rigid; in that case also flip, for each needy
// vertex, an edge of its link whose ends both have a triangle to spare, so
// that it gets its triangle back from vertices that can afford it (both ends
// are needy when the rigid vertex's boundary neighbour has three triangles
// and its inner neighbour five: three flips in all). A needy boundary vertex
// that no such flip can serve (when the inner neighbour has six triangles,
// every flip of the boundary neighbour's link leaves a third vertex short)
// is removed instead, its two triangles made one, on trial like the flips
// (boundary_removal.h). Then the interior
// vertices next to the rigid and the needy vertices move jointly (the pattern search of
// joint_relocation.cpp) until every changed triangle has all its angles
// within the bounds, with the margin. The flipped triangles may start below
// the floor (a flip in a thin fan by the boundary makes slivers): for them
// the search treats the floor as a penalty, and only the end state counts. The change is kept only then, and only
// when the bad count of the region around the vertex strictly drops;
// otherwise the positions are restored and the flips undone newest first, so
// a failed attempt leaves the mesh bit-identical. Boundary vertices never
// move, so the boundary polyline and its corners stay as they are.
//
// Reach: the rigid and the needy vertex belong to the bad triangle; the
// flips change triangles within two edges of it, the moved vertices lie
// within two edges of it, and what the moves read within four: the engine
// runs this only with patches of three rings (see patch_rings).
#include <algorithm>
#include <cmath>

#include "kernels/boundary_removal.h"
#include "kernels/edge_flip.h"
#include "kernels/operator.h"
#include "mesh/vertex_rings.h"

namespace ninety {

namespace {

// A vertex that cannot be non-obtuse on a flat surface: two triangles on the
// boundary, four or fewer inside.
int32_t least_triangles(const CornerMesh& mesh, int32_t u) { return mesh.is_boundary_vertex(u) ? 3 : 5; }
bool rigid(const CornerMesh& mesh, int32_t u) { return mesh.valence(u) < least_triangles(mesh, u); }
bool rigid_after_losing_one(const CornerMesh& mesh, int32_t u) {
  return mesh.valence(u) - 1 < least_triangles(mesh, u);
}

// Adds the triangles around `vertices` to `faces`, then sorts and dedups it.
void add_stars(const CornerMesh& mesh, const std::vector<int32_t>& vertices, std::vector<int32_t>& faces) {
  std::vector<int32_t> star;
  for (int32_t u : vertices) {
    vertex_star(mesh, u, star);
    faces.insert(faces.end(), star.begin(), star.end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

// The triangles around the vertices within `depth` edges of v.
std::vector<int32_t> faces_within(const CornerMesh& mesh, int32_t v, int depth) {
  std::vector<int32_t> vertices{v}, faces;
  walk_rings(mesh, vertices, depth, RingSteps::Both);
  add_stars(mesh, vertices, faces);
  return faces;
}

// All angles of triangle t within [min_angle, max_angle], with the margin.
bool within_bounds(const CornerMesh& mesh, int32_t t, const AngleBounds& bounds) {
  double angles[3];
  triangle_angles(position(mesh, mesh.V[3 * t]), position(mesh, mesh.V[3 * t + 1]), position(mesh, mesh.V[3 * t + 2]),
                  angles);
  for (double a : angles)
    if (a > bounds.max_angle - bounds.margin || a < bounds.min_angle + bounds.margin) return false;
  return true;
}

class Transfer {
 public:
  Transfer(OperatorContext& ctx, int32_t v, RandomStream& rng)
      : ctx_(ctx), mesh_(ctx.mesh), v_(v), rng_(rng), region_(faces_within(ctx.mesh, v, 3)) {
    bad_before_ = bad_among(mesh_, region_, cos_degrees(ctx.bounds.max_angle));
  }

  // Tries every admissible flip of v's link (with its compensating flips);
  // true when one committed.
  bool run(int32_t t) {
    if (bad_before_ == 0) return false;  // nothing to repair here
    std::vector<int32_t> corners, needy;
    mesh_.corners_around(v_, corners);
    for (int32_t k : corners) {
      const int32_t p = mesh_.V[CornerMesh::next(k)], q = mesh_.V[CornerMesh::prev(k)];
      needy.clear();
      for (int32_t u : {p, q})
        if (rigid_after_losing_one(mesh_, u)) needy.push_back(u);
      // Only a vertex of the bad triangle may be left short for a while (the reach).
      if (std::any_of(needy.begin(), needy.end(), [&](int32_t u) { return !triangle_has(t, u); })) continue;
      FlipRecord first;
      if (!flip_edge(mesh_, k, ctx_.bounds, first)) continue;
      flipped_ = {first.t1, first.t2};
      if (compensate(needy, 0)) {
        for (const BoundaryRemovalRecord& removal : removed_) commit_boundary_removal(ctx_, removal);
        return true;
      }
      undo_flip(mesh_, first);
    }
    return false;
  }

 private:
  std::vector<int32_t> flipped_sorted() const {
    std::vector<int32_t> f = flipped_;
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    return f;
  }

  bool triangle_has(int32_t t, int32_t u) const {
    return mesh_.V[3 * t] == u || mesh_.V[3 * t + 1] == u || mesh_.V[3 * t + 2] == u;
  }

  // Gives needy[i], needy[i + 1], ... each its triangle back by a flip of an
  // edge of its link whose ends both have one to spare, then settles; every
  // combination in turn, undoing what fails.
  bool compensate(const std::vector<int32_t>& needy, std::size_t i) {
    if (i == needy.size()) return settle(needy);
    std::vector<int32_t> corners;
    mesh_.corners_around(needy[i], corners);
    for (int32_t k : corners) {
      const int32_t e1 = mesh_.V[CornerMesh::next(k)], e2 = mesh_.V[CornerMesh::prev(k)];
      if (e1 == v_ || e2 == v_ || rigid_after_losing_one(mesh_, e1) || rigid_after_losing_one(mesh_, e2)) continue;
      FlipRecord flip;
      if (!flip_edge(mesh_, k, ctx_.bounds, flip)) continue;
      flipped_.insert(flipped_.end(), {flip.t1, flip.t2});
      if (compensate(needy, i + 1)) return true;
      flipped_.resize(flipped_.size() - 2);
      undo_flip(mesh_, flip);
    }
    // A needy boundary vertex the flips left with two triangles on a
    // straight stretch can go instead: its two triangles become one (the
    // boundary's ejection), taking from its inner neighbour the triangle the
    // flip gave it, so the rigid vertex keeps its new one. Where every flip
    // of the needy vertex's link would leave a third vertex short, this is
    // the way out (a two-triangle boundary vertex beside a six-valent one).
    BoundaryRemovalRecord removal;
    if (mesh_.is_boundary_vertex(needy[i]) && remove_boundary_vertex_on_trial(mesh_, needy[i], removal)) {
      const std::vector<int32_t> flipped_before = flipped_;
      // The merged triangle is new, as the flipped ones are; the other slot is dead.
      flipped_.erase(std::remove(flipped_.begin(), flipped_.end(), removal.gone), flipped_.end());
      flipped_.push_back(removal.kept);
      removed_.push_back(removal);
      if (compensate(needy, i + 1)) return true;
      removed_.pop_back();
      flipped_ = flipped_before;
      undo_boundary_removal(mesh_, removal);
    }
    return false;
  }

  // With the flips done: keeps them when the positions as they are, or after
  // a joint move of the interior vertices next to v and the needy vertices, pass.
  bool settle(const std::vector<int32_t>& needy) {
    std::vector<int32_t> movable, corners;
    auto add = [&](int32_t u) {
      if (!mesh_.is_boundary_or_pinned(u) && std::find(movable.begin(), movable.end(), u) == movable.end())
        movable.push_back(u);
    };
    std::vector<int32_t> centres;
    for (int32_t u : needy)
      if (mesh_.vertex_alive(u)) centres.push_back(u);  // a removed one is gone
    centres.push_back(v_);
    for (int32_t centre : centres) {
      add(centre);
      mesh_.corners_around(centre, corners);
      for (int32_t c : corners) add(mesh_.V[CornerMesh::next(c)]);
    }
    changed_ = flipped_;
    add_stars(mesh_, movable, changed_);
    alive_region_.clear();
    for (int32_t f : region_)
      if (mesh_.face_alive(f)) alive_region_.push_back(f);
    auto verdict = [&]() -> int32_t {
      for (int32_t f : changed_)
        if (!within_bounds(mesh_, f, ctx_.bounds)) return -1;
      for (const BoundaryRemovalRecord& removal : removed_)
        if (!boundary_removal_faces_like_before(mesh_, removal, ctx_.bounds.cos_fold)) return -1;
      return bad_among(mesh_, alive_region_, cos_degrees(ctx_.bounds.max_angle));
    };
    const int32_t now = verdict();
    const bool kept = (now >= 0 && now < bad_before_) ||
                      (!movable.empty() && joint_search(ctx_, movable, flipped_sorted(), bad_before_, verdict, rng_));
    if (kept && ctx_.slots) ctx_.slots->mark_edited();
    return kept;
  }

  OperatorContext& ctx_;
  CornerMesh& mesh_;
  int32_t v_;
  RandomStream& rng_;
  std::vector<int32_t> region_;  // every triangle the move can change (slots survive flips)
  int32_t bad_before_ = 0;
  std::vector<int32_t> flipped_, changed_;
  std::vector<int32_t> alive_region_;  // region_ without the slots a removal left dead
  std::vector<BoundaryRemovalRecord> removed_;  // removals on trial, oldest first
};

}  // namespace

bool valence_transfer(OperatorContext& ctx, int32_t t, RandomStream& rng) {
  CornerMesh& mesh = ctx.mesh;
  if (!mesh.face_alive(t)) return false;
  // A stream of its own: a failed transfer leaves the caller's as it was.
  RandomStream own = rng;
  for (const int32_t v : vertices_worst_first(mesh, t)) {
    if (!rigid(mesh, v)) continue;
    Transfer transfer(ctx, v, own);
    if (transfer.run(t)) return true;
  }
  return false;
}

}  // namespace ninety
