// Meshes with boundary, for testing how the engine treats boundary loops.
// All are manifold with boundary, consistently oriented with outward (or +z)
// normals, free of zero-area faces and deterministic per seed.
//
//   planar_polygon_with_holes  z = 0 domain: a 7-pointed star-like polygon
//       (about 2 x 2) minus a square hole and a pentagonal hole, so three
//       boundary loops and Euler characteristic 1 - 2 = -1. Boundary points are
//       spaced about target_edge apart (with some jitter); interior points are
//       a jittered hexagonal lattice. The triangulation is the Delaunay
//       triangulation of all points, restricted to the domain: boundary
//       segments are kept Gabriel (no point in their diametral circle; an
//       encroached segment is split), so every one of them is a Delaunay edge.
//       About 4.7 / target_edge^2 triangles.
//   hemisphere  the upper half of the unit sphere (one boundary loop on the
//       equator, Euler characteristic 1): the diamond |u| + |v| <= 1 (an
//       octahedron's upper half seen from +z) carries a square lattice with
//       `resolution` steps per half-axis, each square split along a random
//       diagonal, the lattice jittered (equator points slide along it), then
//       lifted to the octahedron and projected onto the sphere.
//       4 * resolution^2 triangles.
//   open_cylinder  radius 1, no caps (two boundary loops, Euler 0): `around`
//       vertices per ring, `along` bands, jittered rings, each quad split along
//       a randomly chosen diagonal. 2 * around * along triangles.
#pragma once
#include <cstdint>

#include "mesh/flat_mesh.h"

namespace ninety::generate {

// 2e-4 <= target_edge <= 0.1, else std::invalid_argument.
FlatMesh planar_polygon_with_holes(double target_edge, uint64_t seed);

// resolution >= 1.
FlatMesh hemisphere(int resolution, uint64_t seed);

// around >= 3, along >= 1.
FlatMesh open_cylinder(int around, int along, uint64_t seed);

}  // namespace ninety::generate
