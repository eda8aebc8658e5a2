// Boundary vertex removal on trial, for moves that change the topology on
// trial (valence transfer) and keep the change only when the whole move
// commits. The edit is remove_boundary_vertex's without its acceptance test,
// made in place: the first of the vertex's two triangles becomes the merged
// one, the second and the vertex are marked dead. Then either
// commit_boundary_removal hands the dead slots to the allocator, or
// undo_boundary_removal puts back exactly what the edit overwrote.
#pragma once
#include <array>
#include <cstdint>

#include "kernels/operator.h"
#include "kernels/triangle_pair_rows.h"

namespace ninety {

struct BoundaryRemovalRecord {
  int32_t vertex = -1, kept = -1, gone = -1;  // kept: the merged triangle's slot
  TrianglePairRows rows;                      // of kept, then of gone, as they were
  std::array<int32_t, 2> across{}, across_O{};  // corners outside the merged triangle's inner edges
  std::array<int32_t, 3> ring{}, ring_corner{};
  int32_t vertex_corner = -1;
  std::array<Vec3, 2> old_normal;  // of the two triangles merged
};

// False, changing nothing, unless v is a mesh-boundary vertex with two
// triangles on a straight stretch of boundary, whose inner neighbour keeps
// at least three and whose boundary neighbours share no edge yet. The
// merged triangle's angles are the caller's to judge.
bool remove_boundary_vertex_on_trial(CornerMesh& mesh, int32_t v, BoundaryRemovalRecord& record);
void undo_boundary_removal(CornerMesh& mesh, const BoundaryRemovalRecord& record);
// True when the merged triangle faces within the fold bound of both of the
// triangles it replaced (at the positions as they are now).
bool boundary_removal_faces_like_before(const CornerMesh& mesh, const BoundaryRemovalRecord& record, double cos_fold);
void commit_boundary_removal(OperatorContext& ctx, const BoundaryRemovalRecord& record);

}  // namespace ninety
