// Delaunay triangulation of a planar point set (Bowyer-Watson): points are
// inserted along a Hilbert curve, located by a visibility walk from the last
// insertion, and each insertion re-triangulates the cavity of triangles whose
// circumcircle holds the new point. In floating point the cavity is checked
// to be star-shaped from the point (and shrunk to the containing triangle
// when it is not), so the output is always a valid triangulation of the
// convex hull, Delaunay up to rounding. Memory is O(n).
#pragma once
#include <cstdint>
#include <vector>

namespace ninety::generate {

// Triangles (3 point indices each, counter-clockwise) covering the convex
// hull of the points. Points must be finite and pairwise distinct; fewer than
// three points or all collinear give no triangles.
std::vector<int32_t> delaunay_2d(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace ninety::generate
