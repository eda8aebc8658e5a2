// The short-edge collapse: one half of the topological clean-up before the
// centroid smoothing (engine/rigid_cleanup.cpp). Marching cubes puts two vertices almost on top of each other
// wherever the surface passes near a grid corner; the edge between them
// is the short side of two slivers whose other two angles are both within
// a degree or two of 90. Such a pair is rigid: any move of either vertex
// across the short edge makes a sliver obtuse, and any new vertex next to
// it must lie in the thin slab over the short edge. An obtuse triangle
// beside two such pairs can resist every operator for hundreds of passes.
//
// The move removes both vertices and their stars and fills the void with
// one new vertex: at the first of the two old positions, the short edge's
// midpoint on the surface, or toward the ring's centroid from there (1,
// 1/2, 1/4, 1/8 of the way, projected on the input surface), whose fan is
// better than the removed triangles and nowhere worse in the smoothing's
// sense (kernels/centroid_smoothing.h: no more obtuse triangles, the
// largest angle no larger, the smallest no smaller, one of them strictly
// better), above the angle floor and within the fold and crease bounds.
// The two slivers go with it, so the smallest angle usually rises.
#pragma once
#include <array>
#include <cstdint>

#include "kernels/operator.h"

namespace ninety {

// Collapses interior edge (u, w) as above; returns the new vertex, or -1
// when no candidate qualifies (the mesh is then untouched). Takes slots
// from ctx.slots (else the mesh's free lists); reads and writes within
// two edges of u and w.
int32_t collapse_short_edge(OperatorContext& ctx, int32_t u, int32_t w);

// Collapses, as above, the edge across the smallest angle of each triangle
// that shares a vertex with triangle t and whose smallest angle is below
// `degrees`, one after the other while t lives; true when any went. The
// escape for a triangle that resists: reads and writes within three edges
// of t's vertices.
bool collapse_slivers_beside(OperatorContext& ctx, int32_t t, double degrees);

// The edge across the smallest angle of triangle t when that angle is
// below `sliver_degrees` and both ends are interior vertices, as
// {u, w}; {-1, -1} otherwise.
std::array<int32_t, 2> sliver_edge(const CornerMesh& mesh, int32_t t, double sliver_degrees);

}  // namespace ninety
