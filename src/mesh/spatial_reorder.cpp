// Morton reordering of a flat mesh, in place (see spatial_reorder.h).
#include "mesh/spatial_reorder.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

#include "mesh/morton.h"
#include "mesh/sort_distinct.h"

namespace ninety {

namespace {

// values[i] moves to values[slot[i]].
template <class T>
void scatter(std::vector<T>& values, const std::vector<int32_t>& slot) {
  std::vector<T> moved(values.size());
  tbb::parallel_for(std::size_t{0}, values.size(),
                    [&](std::size_t i) { moved[static_cast<std::size_t>(slot[i])] = values[i]; });
  values.swap(moved);
}

}  // namespace

SpatialReorder spatially_reorder(FlatMesh& mesh) {
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  SpatialReorder out;
  const MortonGrid grid = MortonGrid::over_points(nv, [&](std::size_t i, double* p) {
    p[0] = mesh.x[i];
    p[1] = mesh.y[i];
    p[2] = mesh.z[i];
  });
  out.vertex_slot.resize(nv);
  {
    // (key, index): sorted, equal keys keep their order. The pairs are
    // distinct, so a parallel sort gives the one order a serial sort does.
    std::vector<std::pair<uint64_t, int32_t>> keyed(nv);
    tbb::parallel_for(std::size_t{0}, nv, [&](std::size_t i) {
      keyed[i] = {grid.key(mesh.x[i], mesh.y[i], mesh.z[i]), static_cast<int32_t>(i)};
    });
    sort_distinct(keyed);
    tbb::parallel_for(std::size_t{0}, nv, [&](std::size_t j) {
      out.vertex_slot[static_cast<std::size_t>(keyed[j].second)] = static_cast<int32_t>(j);
    });
  }
  scatter(mesh.x, out.vertex_slot);
  scatter(mesh.y, out.vertex_slot);
  scatter(mesh.z, out.vertex_slot);
  tbb::parallel_for(std::size_t{0}, mesh.faces.size(), [&](std::size_t c) {
    mesh.faces[c] = out.vertex_slot[static_cast<std::size_t>(mesh.faces[c])];
  });

  // Faces by their smallest vertex: a stable counting sort.
  auto smallest = [&](std::size_t f) {
    return static_cast<std::size_t>(std::min({mesh.faces[3 * f], mesh.faces[3 * f + 1], mesh.faces[3 * f + 2]}));
  };
  std::vector<int32_t> first_of(nv + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) ++first_of[smallest(f) + 1];
  for (std::size_t v = 0; v < nv; ++v) first_of[v + 1] += first_of[v];
  out.face_slot.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) out.face_slot[f] = first_of[smallest(f)]++;
  first_of = {};
  std::vector<int32_t> moved(mesh.faces.size());
  tbb::parallel_for(std::size_t{0}, nf, [&](std::size_t f) {
    const auto g = static_cast<std::size_t>(out.face_slot[f]);
    for (int k = 0; k < 3; ++k) moved[3 * g + k] = mesh.faces[3 * f + k];
  });
  mesh.faces.swap(moved);
  return out;
}

}  // namespace ninety
