// The valence-raising flip: the other half of the topological clean-up
// before the centroid smoothing (engine/rigid_cleanup.cpp).
// On a nearly flat part of a surface the apex angles of an interior vertex
// sum to almost 360 degrees, so a vertex with four triangles has an angle
// of at least 90 degrees unless all four are exactly right, and one with
// three always has one above: no move of any vertex fixes it. Marching
// cubes makes many such vertices (on the 1M sphere about 4% of the
// vertices carry a third of the obtuse triangles the smoothing leaves).
//
// The move flips an edge of the vertex's link, so that the vertex gains
// the neighbour across it, then keeps the vertex where it is or moves it
// toward a centroid as the smoothing does (kernels/centroid_smoothing.h).
// It is kept when the five triangles of the new star are better than the
// five they replace (the old star and the triangle across the flipped
// edge) and nowhere worse, in the smoothing's sense: no more obtuse
// triangles, the largest angle no larger, the smallest no smaller, one of
// them strictly better; plus the angle floor, fold and crease bounds.
// Otherwise the flip is undone exactly. The link's edges are tried with
// the best-connected endpoints first, since each endpoint loses a triangle.
#pragma once
#include <array>
#include <cstdint>

#include "kernels/operator.h"

namespace ninety {

// The most triangles a rigid interior vertex has under `bounds`: its apex
// angles, summing to about 360 degrees, cannot all be within the bound
// (except exactly at it) with this many or fewer. 4 at 90 degrees, 5 below 72.
int32_t rigid_valence(const AngleBounds& bounds);

// Applies the move to interior vertex v with at most rigid_valence
// triangles (any other vertex is left alone); true when the mesh changed. `changed` gets
// v, the flipped edge's endpoints and v's new neighbour. Reads and writes
// within two edges of v.
bool raise_valence_by_flip(OperatorContext& ctx, int32_t v, std::array<int32_t, 4>* changed = nullptr);

}  // namespace ninety
