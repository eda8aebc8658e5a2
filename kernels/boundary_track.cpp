// BoundaryTrack: which input boundary segment each boundary vertex lies on,
// so that boundary vertices slide along the input polyline (see operator.h).
#include <algorithm>

#include "kernels/operator.h"

namespace ninety {

void BoundaryTrack::init(const CornerMesh& mesh, const SurfaceIndex& surface) {
  const auto& seg = surface.boundary_segments();
  const std::size_t ns = seg.size() / 2;
  segment_of_vertex.assign(static_cast<std::size_t>(mesh.vertex_slots()), -1);
  next_segment.assign(ns, -1);
  // An input vertex starts at most one boundary segment in a manifold mesh.
  for (std::size_t s = 0; s < ns; ++s) segment_of_vertex[seg[2 * s]] = static_cast<int32_t>(s);
  for (std::size_t s = 0; s < ns; ++s) next_segment[s] = segment_of_vertex[seg[2 * s + 1]];
}

}  // namespace ninety
