// The input boundary polyline between two working boundary vertices, as
// pieces a new boundary vertex may be sampled on, and which input segment
// a sampled point lies on.
#pragma once
#include <cstdint>
#include <vector>

#include "kernels/operator.h"

namespace ninety {

// The input boundary path from working vertex `from` to `to` (walking the
// input loop forward), as segment pieces with the input segment of each.
bool boundary_path(const OperatorContext& ctx, int32_t from, int32_t to, SampleDomain& pieces,
                   std::vector<int32_t>& piece_segment);
// The input segment of the piece nearest to p.
int32_t segment_under(const SampleDomain& pieces, const std::vector<int32_t>& piece_segment, Vec3 p);

}  // namespace ninety
