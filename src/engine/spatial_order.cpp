// Morton order of face centroids (see spatial_order.h).
#include "engine/spatial_order.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace ninety {

namespace {

// The low 21 bits of x spread to every third bit.
uint64_t spread_bits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace

void spatial_order(const CornerMesh& mesh, const std::vector<int32_t>& faces, std::vector<int32_t>& order) {
  const std::size_t n = faces.size();
  thread_local std::vector<double> centroid;  // scratch: 3 per face
  centroid.resize(3 * n);
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t* v = &mesh.V[3 * static_cast<std::size_t>(faces[i])];
    const double c[3] = {(mesh.x[v[0]] + mesh.x[v[1]] + mesh.x[v[2]]) / 3,
                         (mesh.y[v[0]] + mesh.y[v[1]] + mesh.y[v[2]]) / 3,
                         (mesh.z[v[0]] + mesh.z[v[1]] + mesh.z[v[2]]) / 3};
    for (int k = 0; k < 3; ++k) {
      centroid[3 * i + k] = c[k];
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  // One cube of 2^21 cells a side over the centroids' box.
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.0});
  const double cells = static_cast<double>((1 << 21) - 1);
  const double scale = extent > 0 ? cells / extent : 0.0;
  thread_local std::vector<std::pair<uint64_t, int32_t>> keyed;
  keyed.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const double cell = std::clamp((centroid[3 * i + k] - lo[k]) * scale, 0.0, cells);
      key |= spread_bits(static_cast<uint64_t>(cell)) << k;
    }
    keyed[i] = {key, static_cast<int32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  order.resize(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
}

}  // namespace ninety
