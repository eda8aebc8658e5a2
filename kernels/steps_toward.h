// The farthest of a few steps toward a target on the input surface: the
// search that the attractor and repeller pulls (pull_vertex), the centroid
// smoothing and the short-edge collapse share in place of darts.
#pragma once
#include <optional>

#include "surface/surface_index.h"

namespace ninety {

// Tries 1, 1/2, 1/4 and 1/8 of the way from `from` (a point on the input
// surface) toward `target`, each projected on the surface, and returns the
// first projection `accept` takes (it gets the closest-point answer, whose
// distance is infinite when the search found nothing); nullopt when none.
template <class Accept>
std::optional<Vec3> farthest_step_toward(const SurfaceIndex& surface, Vec3 from, Vec3 target, const Accept& accept) {
  const Vec3 toward = target - from;
  for (double step : {1.0, 0.5, 0.25, 0.125}) {
    // `from` lies on the surface, step * |toward| from the point asked about.
    const SurfaceIndex::Closest closest = surface.closest_point(from + step * toward, step * norm(toward));
    if (accept(closest)) return closest.point;
  }
  return std::nullopt;
}

}  // namespace ninety
