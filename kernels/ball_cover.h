// polygon_covered_by_balls: whether a planar convex polygon lies wholly in
// the union of some balls, decided exactly up to a relative margin.
//
// A strict relocation's new vertex must lie inside every ring edge's slab
// and outside every ring edge's diametral ball. may_hold_apex clips the
// domain by the slabs; what is left of a triangle may be covered by several
// balls together though by none alone, and then every dart thrown on it
// fails (on a 100k marching-cubes sphere all the rejected darts of the
// failed strict relocations failed a ball or a slab). In the polygon's plane
// the balls are disks, and the polygon less the disks, when not empty, has a
// corner among the polygon's corners, the points where a circle crosses an
// edge and the points where two circles cross: those are the only
// candidates to try.
#pragma once
#include <vector>

#include "mesh/vec3.h"

namespace ninety {

struct Ball {
  Vec3 center;
  double radius2 = 0;  // squared radius
};

// True when every point of the convex polygon poly[0..n-1] (corners in
// order, in the plane through them with unit normal `normal`) lies inside
// some ball, by a relative margin far above rounding: then no point of the
// polygon is outside every ball. False says nothing.
bool polygon_covered_by_balls(const Vec3* poly, int n, Vec3 normal, const std::vector<Ball>& balls);

}  // namespace ninety
