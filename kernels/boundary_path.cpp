// Walking the input boundary polyline (see boundary_path.h).
#include "kernels/boundary_path.h"

#include <limits>

namespace ninety {

bool boundary_path(const OperatorContext& ctx, int32_t from, int32_t to, SampleDomain& pieces,
                   std::vector<int32_t>& piece_segment) {
  const auto& seg = ctx.surface.boundary_segments();
  const auto& track = ctx.boundary;
  if (track.segment_of_vertex.size() <= static_cast<std::size_t>(std::max(from, to))) return false;
  int32_t s = track.segment_of_vertex[from];
  const int32_t last = track.segment_of_vertex[to];
  if (s < 0 || last < 0) return false;
  pieces.arity = 2;
  pieces.clear();
  piece_segment.clear();
  Vec3 start = position(ctx.mesh, from);
  for (int steps = 0; steps < 64; ++steps) {
    const Vec3 end = (s == last) ? position(ctx.mesh, to) : ctx.surface.vertex(seg[2 * s + 1]);
    pieces.points.insert(pieces.points.end(), {start, end});
    piece_segment.push_back(s);
    if (s == last) return true;
    s = track.next_segment[s];
    if (s < 0) return false;
    start = ctx.surface.vertex(seg[2 * s]);
  }
  return false;
}

int32_t segment_under(const SampleDomain& pieces, const std::vector<int32_t>& piece_segment, Vec3 p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < piece_segment.size(); ++i) {
    const double d = norm(closest_point_on_segment(p, pieces.points[2 * i], pieces.points[2 * i + 1]) - p);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return piece_segment[best];
}

}  // namespace ninety
