// One edge flip that can be undone exactly: for moves that change the
// topology on trial (flip-then-relocate, valence transfer) and keep the
// change only when the whole move commits.
#pragma once
#include <array>
#include <cstdint>

#include "kernels/fan_constraints.h"
#include "kernels/triangle_pair_rows.h"
#include "mesh/corner_mesh.h"

namespace ninety {

// What a flip overwrites, so that it can be undone exactly.
struct FlipRecord {
  int32_t t1 = -1, t2 = -1;
  TrianglePairRows rows;  // of t1 and t2 as they were
  std::array<int32_t, 4> outside{}, vertices{}, vertex_corner{};
};

// Flips the edge facing corner c of triangle (w, a, b) with its neighbour
// (d, b, a) into (w, a, d), (d, b, w); the two triangles keep their slots.
// Refuses a boundary edge, an edge whose flip would duplicate the edge
// (w, d) or leave a vertex with fewer than three triangles (two at a mesh
// boundary), and a flip that folds: each new triangle must face within the
// fold bound of both old ones. False leaves the mesh untouched.
bool flip_edge(CornerMesh& mesh, int32_t c, const AngleBounds& bounds, FlipRecord& record);
// Puts back exactly what flip_edge overwrote (undo flips newest first).
void undo_flip(CornerMesh& mesh, const FlipRecord& record);

struct OperatorContext;
// Flips the edge across bad triangle t's largest angle when both new
// triangles are within the bounds (as in Strict mode), their smallest angle
// is no smaller than the two old triangles' (a Delaunay flip's property),
// they fold against the old ones and crease against their outside
// neighbours no more than allowed: a fix that moves no vertex and reads and
// writes only t's one-ring. False leaves the mesh as it was.
bool flip_fixes(OperatorContext& ctx, int32_t t);

}  // namespace ninety
