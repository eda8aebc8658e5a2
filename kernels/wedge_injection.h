// Wedge injection: split a bad triangle's largest angle with a new vertex
// sampled in a wedge of a neighbouring vertex's star.
//
// What: bad triangle t = (a, u, w) with its largest angle at a. For u (and
// then w), the void is t with the next 2..5 triangles round u, turning away
// from a (across edge u-w first); it is re-filled from one new vertex p on
// the input surface (injection's resample, strict). a stays on the void's
// ring, so the edge a-p splits the angle at a into two, and a gains a
// triangle; u keeps the edges to its star's other triangles.
//
// Why: the angle that keeps t bad may belong to a vertex that no relocation
// can fix, because it is too short of triangles: a boundary vertex with two
// triangles on a stretch of boundary whose interior angle is above 180
// degrees, a boundary corner wider than 90 degrees covered by one triangle,
// or a triangle with its three vertices on a nearly straight boundary (the
// middle one's angle near 180). Corners never move, so the angle must be
// split; the smaller voids of injection give p three or four triangles
// (which cannot all be non-obtuse on a flat surface), so the wedge is taken
// wider, up to six triangles round p.
//
// When no wedge takes a new vertex as it is, u may lie on the straight line
// from a to the wedge's far end (the rows of a structured scan): its angle
// in the wedge is then 180 degrees, which p cannot split into two below 90.
// So u (interior only) first moves on the input surface, keeping its other
// triangles strictly within the bounds, to where that angle is at most 176,
// 168 or 155 degrees, and the injection is tried again; u goes back exactly
// where it was when it fails.
//
// Inputs: the context (bounds, sampler), the bad triangle, a random stream.
// Preconditions: t alive. Reach: the void lies in the star of a vertex u of
// t, and u is the only vertex moved; what the resample and the move read
// (the triangles across their rings) lies within two edges of t: patches
// of two rings.
// Commit or identical: inject_into changes nothing unless every new
// triangle is within the bounds; the boundary edges of the void stay mesh
// boundary edges (p is joined to both ends), so the boundary polyline and
// its corners are kept. True when the mesh changed.
#pragma once
#include <cstdint>
#include <vector>

#include "kernels/operator.h"

namespace ninety {

bool wedge_injection(OperatorContext& ctx, int32_t t, RandomStream& rng);

// The voids tried, in order (for the tests): t with the next 2..5 triangles
// round each other vertex of t, turning away from the largest angle's vertex.
std::vector<std::vector<int32_t>> wedge_face_sets(const CornerMesh& mesh, int32_t t);

}  // namespace ninety
