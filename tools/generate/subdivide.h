// Midpoint subdivision: each triangle becomes four by splitting its edges at
// their midpoints (one shared vertex per edge, boundary edges included), with
// the orientation kept. Positions are not smoothed, so the surface is
// unchanged; vertex and face order are deterministic (old vertices first, then
// one per edge in EdgeIndex order).
#pragma once
#include "mesh/flat_mesh.h"

namespace ninety::generate {

// levels >= 0 (0 returns a copy). Throws std::invalid_argument for levels < 0
// and std::length_error when the result would exceed 32-bit indices.
FlatMesh subdivide_midpoint(const FlatMesh& mesh, int levels);

}  // namespace ninety::generate
