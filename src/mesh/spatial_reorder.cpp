// Morton reordering of a flat mesh (see spatial_reorder.h).
#include "mesh/spatial_reorder.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "mesh/morton.h"

namespace ninety {

SpatialReorder spatially_reordered(const FlatMesh& input) {
  const std::size_t nv = input.num_vertices(), nf = input.num_faces();
  SpatialReorder out;
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < nv; ++i) {
    const double p[3] = {input.x[i], input.y[i], input.z[i]};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const MortonGrid grid = MortonGrid::over(lo, hi);
  // (key, input index): sorted, equal keys keep the input order.
  std::vector<std::pair<uint64_t, int32_t>> keyed(nv);
  tbb::parallel_for(std::size_t{0}, nv, [&](std::size_t i) {
    keyed[i] = {grid.key(input.x[i], input.y[i], input.z[i]), static_cast<int32_t>(i)};
  });
  std::sort(keyed.begin(), keyed.end());

  out.vertex_slot.resize(nv);
  out.mesh.x.resize(nv);
  out.mesh.y.resize(nv);
  out.mesh.z.resize(nv);
  tbb::parallel_for(std::size_t{0}, nv, [&](std::size_t j) {
    const int32_t i = keyed[j].second;
    out.vertex_slot[static_cast<std::size_t>(i)] = static_cast<int32_t>(j);
    out.mesh.x[j] = input.x[static_cast<std::size_t>(i)];
    out.mesh.y[j] = input.y[static_cast<std::size_t>(i)];
    out.mesh.z[j] = input.z[static_cast<std::size_t>(i)];
  });
  keyed = {};

  // Faces by their smallest new vertex: a stable counting sort.
  std::vector<int32_t> first_of(nv + 1, 0);
  auto smallest = [&](std::size_t f) {
    const int32_t* c = &input.faces[3 * f];
    return std::min({out.vertex_slot[static_cast<std::size_t>(c[0])], out.vertex_slot[static_cast<std::size_t>(c[1])],
                     out.vertex_slot[static_cast<std::size_t>(c[2])]});
  };
  for (std::size_t f = 0; f < nf; ++f) ++first_of[static_cast<std::size_t>(smallest(f)) + 1];
  for (std::size_t v = 0; v < nv; ++v) first_of[v + 1] += first_of[v];
  out.face_slot.resize(nf);
  out.mesh.faces.resize(3 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto g = static_cast<std::size_t>(first_of[static_cast<std::size_t>(smallest(f))]++);
    out.face_slot[f] = static_cast<int32_t>(g);
    for (int k = 0; k < 3; ++k)
      out.mesh.faces[3 * g + k] = out.vertex_slot[static_cast<std::size_t>(input.faces[3 * f + k])];
  }
  return out;
}

}  // namespace ninety
