// bucket_edges (see edge_buckets.h).
#include "mesh/edge_buckets.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace ninety {

EdgeBuckets bucket_edges(const std::vector<int32_t>& V, std::size_t n_vertices) {
  EdgeBuckets b;
  const int32_t corners = static_cast<int32_t>(V.size());
  auto low = [&](int32_t c) { return std::min(EdgeBuckets::from(V, c), EdgeBuckets::to(V, c)); };
  auto high = [&](int32_t c) { return std::max(EdgeBuckets::from(V, c), EdgeBuckets::to(V, c)); };
  b.first.assign(n_vertices + 1, 0);
  b.corners.resize(V.size());
  for (int32_t c = 0; c < corners; ++c) ++b.first[static_cast<std::size_t>(low(c)) + 1];
  for (std::size_t v = 0; v < n_vertices; ++v) b.first[v + 1] += b.first[v];
  {
    std::vector<int32_t> fill(b.first.begin(), b.first.end() - 1);
    for (int32_t c = 0; c < corners; ++c) b.corners[fill[low(c)]++] = c;
  }
  // By the other end, then by corner (the bucket is already in corner
  // order). Buckets hold a vertex's edges: insertion sort unless huge.
  // Buckets are disjoint, so they are sorted in parallel (the same result).
  auto by_high = [&](int32_t l, int32_t r) { return high(l) < high(r); };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_vertices, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      int32_t* first = b.corners.data() + b.first[v];
      int32_t* last = b.corners.data() + b.first[v + 1];
      if (last - first > 32) {
        std::stable_sort(first, last, by_high);
      } else {
        for (int32_t* it = first + 1; it < last; ++it)
          for (int32_t* j = it; j > first && by_high(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
      }
    }
  });
  return b;
}

}  // namespace ninety
