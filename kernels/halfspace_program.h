// Whether half-spaces of 3D space have a point in common inside a cube: a
// small linear program (Seidel's incremental algorithm, in a fixed order so
// the answer is the same on every run), for proofs that a void has no apex
// before any surface query (FanConstraints::convex_conditions_disjoint).
#pragma once
#include <vector>

#include "mesh/vec3.h"

namespace ninety {

// The points p with dot(p - origin, dir) >= 0; dir need not be a unit vector.
struct HalfSpace {
  Vec3 origin, dir;
};

// True when some point p with |p - centre| <= half_size in every coordinate
// lies in every half-space of `cuts`, each taken a relative 1e-13 (of
// half_size + |centre|) wider, so that rounding on coincident planes cannot
// make a set look empty. Callers that need a one-sided "empty" verdict move
// their planes out by a margin far above that first.
bool cube_meets_halfspaces(Vec3 centre, double half_size, const std::vector<HalfSpace>& cuts);

}  // namespace ninety
