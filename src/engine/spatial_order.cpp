// Morton order of face centroids (see spatial_order.h).
#include "engine/spatial_order.h"

#include <algorithm>
#include <utility>

#include "mesh/morton.h"

namespace ninety {

void spatial_order(const CornerMesh& mesh, const std::vector<int32_t>& faces, std::vector<int32_t>& order) {
  const std::size_t n = faces.size();
  thread_local std::vector<double> centroid;  // scratch: 3 per face
  centroid.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t* v = &mesh.V[3 * static_cast<std::size_t>(faces[i])];
    centroid[3 * i] = (mesh.x[v[0]] + mesh.x[v[1]] + mesh.x[v[2]]) / 3;
    centroid[3 * i + 1] = (mesh.y[v[0]] + mesh.y[v[1]] + mesh.y[v[2]]) / 3;
    centroid[3 * i + 2] = (mesh.z[v[0]] + mesh.z[v[1]] + mesh.z[v[2]]) / 3;
  }
  const MortonGrid grid = MortonGrid::over_points(n, [&](std::size_t i, double* p) {
    for (int k = 0; k < 3; ++k) p[k] = centroid[3 * i + k];
  });
  thread_local std::vector<std::pair<uint64_t, int32_t>> keyed;
  keyed.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const uint64_t key = grid.key(centroid[3 * i], centroid[3 * i + 1], centroid[3 * i + 2]);
    keyed[i] = {key, static_cast<int32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  order.resize(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
}

}  // namespace ninety
