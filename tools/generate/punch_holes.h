// punch_holes: turns a mesh into an open scan with holes and jagged
// boundaries, the way a scanner leaves what it did not see. `holes` times,
// a random face is the seed of a blob grown over shared edges, a random
// face of the blob's front at a time, to between 1 and `max_faces` faces
// (so its rim is ragged: spikes, notches, triangles with all three
// vertices on the boundary); the blob's faces are removed. Blobs may touch,
// leaving pinched (non-manifold) vertices and tiny islands, as real scans
// do. Vertices no face uses any more are dropped, the rest keep their order.
// Deterministic per seed.
#pragma once
#include <cstdint>

#include "mesh/flat_mesh.h"

namespace ninety::generate {

// holes >= 0, max_faces >= 1; a mesh left without faces keeps one (the
// lowest-numbered seed is spared), so the result is always a mesh.
void punch_holes(FlatMesh& mesh, int holes, int max_faces, uint64_t seed);

}  // namespace ninety::generate
