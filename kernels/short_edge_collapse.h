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

// The same for `count` (2 or 3) interior vertices joined by edges, a short
// edge or a triangle: their stars are removed together and refilled from
// one new vertex, tried at each old position, then at the cluster's centre
// on the surface and toward the ring's centroid; the same acceptance,
// except that for three each new triangle must face within the fold bound
// of the input surface's normal near it (the removed triangles there are
// needles, whose normals say little). Reads and writes within two edges
// of the cluster.
// Refused (-1) where it would shrink a small closed component to a
// tetrahedron or a triangular bipyramid (refill_shrinks_small_component).
int32_t collapse_cluster(OperatorContext& ctx, const int32_t* cluster, int count);

// Where a pair will not collapse because a third vertex lies as close, as
// at a triangle whose three vertices marching cubes put almost on one
// point (their short edges rigid two by two): collapses the three vertices
// of a triangle on edge (u, w) whose other sides are at most
// kTinyTriangleRatio times |uw| and whose third vertex is one of `near` or
// next to one (so that, with u and w as near, it reads and writes no
// further than collapse_short_edge does from there), as collapse_cluster.
// The new vertex or -1.
constexpr double kTinyTriangleRatio = 4.0;
int32_t collapse_tiny_triangle_on(OperatorContext& ctx, int32_t u, int32_t w, const std::array<int32_t, 3>& near);

// Collapses, as above, the edge across the smallest angle of each triangle
// that shares a vertex with triangle t and whose smallest angle is below
// `degrees` (or, where that edge will not go alone, the tiny triangle on
// it), one after the other while t lives; true when any went. The escape
// for a triangle that resists: reads and writes within four edges of t's
// vertices.
bool collapse_slivers_beside(OperatorContext& ctx, int32_t t, double degrees);

// The edge across the smallest angle of triangle t when that angle is
// below `sliver_degrees` and both ends are interior vertices, as
// {u, w}; {-1, -1} otherwise.
std::array<int32_t, 2> sliver_edge(const CornerMesh& mesh, int32_t t, double sliver_degrees);

}  // namespace ninety
