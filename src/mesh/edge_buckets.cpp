// bucket_edges (see edge_buckets.h).
#include "mesh/edge_buckets.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace ninety {

EdgeBuckets bucket_edges(const std::vector<int32_t>& V, std::size_t n_vertices) {
  EdgeBuckets b;
  const std::size_t corners = V.size();
  auto low = [&](std::size_t c) {
    const auto k = static_cast<int32_t>(c);
    return static_cast<std::size_t>(std::min(EdgeBuckets::from(V, k), EdgeBuckets::to(V, k)));
  };
  // The counting sort in a few blocks of corners at once, each with its
  // own counts: bucket v then takes block 0's corners, then block 1's, and
  // so on, which is corner order, as one serial pass gives (and the sort
  // below orders each bucket anyway). Serial, the two passes over the
  // corners were the longest step of a million-triangle set-up.
  const std::size_t parts = corners < (std::size_t{1} << 18) ? 1 : 4;
  const std::size_t per_part = (corners + parts - 1) / parts;
  std::vector<std::vector<int32_t>> count(parts, std::vector<int32_t>(n_vertices, 0));
  tbb::parallel_for(std::size_t{0}, parts, [&](std::size_t p) {
    for (std::size_t c = p * per_part; c < std::min(corners, (p + 1) * per_part); ++c) ++count[p][low(c)];
  });
  b.first.assign(n_vertices + 1, 0);
  for (std::size_t v = 0; v < n_vertices; ++v) {
    int32_t total = 0;
    for (std::size_t p = 0; p < parts; ++p) total += count[p][v];
    b.first[v + 1] = b.first[v] + total;
  }
  // count[p][v] becomes where block p's first edge of bucket v goes.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_vertices, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      int32_t at = b.first[v];
      for (std::size_t p = 0; p < parts; ++p) {
        const int32_t n = count[p][v];
        count[p][v] = at;
        at += n;
      }
    }
  });
  // Each corner's other end is read once, into its key: the sort and the
  // callers compare keys, not ends looked up again at random in V.
  b.edges.resize(corners);
  tbb::parallel_for(std::size_t{0}, parts, [&](std::size_t p) {
    std::vector<int32_t>& fill = count[p];
    for (std::size_t c = p * per_part; c < std::min(corners, (p + 1) * per_part); ++c) {
      const auto k = static_cast<int32_t>(c);
      const uint64_t high = static_cast<uint32_t>(std::max(EdgeBuckets::from(V, k), EdgeBuckets::to(V, k)));
      b.edges[static_cast<std::size_t>(fill[low(c)]++)] = high << 32 | static_cast<uint32_t>(c);
    }
  });
  count.clear();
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
