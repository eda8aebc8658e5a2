// bucket_edges (see edge_buckets.h).
#include "mesh/edge_buckets.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace ninety {

EdgeBuckets bucket_edges(const std::vector<int32_t>& V, std::size_t n_vertices) {
  EdgeBuckets b;
  const int32_t corners = static_cast<int32_t>(V.size());
  b.first.assign(n_vertices + 1, 0);
  auto low = [&](int32_t c) { return std::min(EdgeBuckets::from(V, c), EdgeBuckets::to(V, c)); };
  for (int32_t c = 0; c < corners; ++c) ++b.first[static_cast<std::size_t>(low(c)) + 1];
  for (std::size_t v = 0; v < n_vertices; ++v) b.first[v + 1] += b.first[v];
  // Each corner's other end is read once, into its key: the sort and the
  // callers compare keys, not ends looked up again at random in V.
  b.edges.resize(V.size());
  {
    std::vector<int32_t> fill(b.first.begin(), b.first.end() - 1);
    for (int32_t c = 0; c < corners; ++c) {
      const uint64_t high = static_cast<uint32_t>(std::max(EdgeBuckets::from(V, c), EdgeBuckets::to(V, c)));
      b.edges[static_cast<std::size_t>(fill[low(c)]++)] = high << 32 | static_cast<uint32_t>(c);
    }
  }
  // By the other end, then by corner. Buckets hold a vertex's edges
  // (insertion sort unless huge) and are disjoint, so they sort in parallel.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_vertices, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      uint64_t* first = b.edges.data() + b.first[v];
      uint64_t* last = b.edges.data() + b.first[v + 1];
      if (last - first > 32) {
        std::sort(first, last);
      } else {
        for (uint64_t* it = first + 1; it < last; ++it)
          for (uint64_t* j = it; j > first && *j < *(j - 1); --j) std::swap(*j, *(j - 1));
      }
    }
  });
  return b;
}

}  // namespace ninety
