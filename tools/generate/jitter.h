// Tangential vertex jitter: makes a regular mesh irregular without changing
// its topology. Each interior vertex, in index order, is displaced in the
// plane orthogonal to its area-weighted normal by a random vector, uniform in
// a disc of radius amplitude * (mean edge length). A move is accepted only if
// no incident face flips or degenerates: its normal turns by less than 60
// degrees, stays on the side of the vertex normal, and its area neither drops
// below a quarter of its old area nor below 1e-10 * mean_edge^2. Otherwise the
// displacement is halved, up to three times, and then the vertex stays put.
// Boundary vertices (and vertices on edges with more than two faces) never
// move, so boundary loops keep their exact shape.
#pragma once
#include <cstdint>

#include "mesh/flat_mesh.h"

namespace ninety::generate {

// amplitude >= 0, relative to the mean edge length (0.2 to 0.4 gives a good
// mix of obtuse triangles). Same mesh and seed -> same result.
// With flat_stars_only, only vertices whose triangles all lie in one plane
// move (within it), so a polyhedral part keeps its exact shape: its creases
// and bevels stay where they are.
void jitter_vertices(FlatMesh& mesh, double amplitude_relative_to_mean_edge, uint64_t seed,
                     bool flat_stars_only = false);

}  // namespace ninety::generate
