// sort_distinct: std::sort on TBB's threads, for elements that are all
// distinct (keyed pairs), so that the sorted order is the only one and does
// not depend on how the work was split. Four blocks are sorted side by side,
// then merged two by two (the merges of a level side by side too).
//
// Built on tbb::parallel_for rather than tbb::parallel_sort: the
// ThreadSanitizer build states TBB's hand-offs for parallel_for and
// parallel_reduce only (scripts/tsan/tbb/), and parallel_sort's tasks are
// invisible to it.
#pragma once
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ninety {

template <class T>
void sort_distinct(std::vector<T>& values) {
  constexpr std::size_t kSerialBelow = std::size_t{1} << 15;
  const std::size_t n = values.size();
  if (n < kSerialBelow) {
    std::sort(values.begin(), values.end());
    return;
  }
  constexpr std::size_t kBlocks = 4;
  std::size_t cut[kBlocks + 1];
  for (std::size_t b = 0; b <= kBlocks; ++b) cut[b] = n * b / kBlocks;
  tbb::parallel_for(std::size_t{0}, kBlocks, [&](std::size_t b) {
    std::sort(values.begin() + static_cast<std::ptrdiff_t>(cut[b]), values.begin() + static_cast<std::ptrdiff_t>(cut[b + 1]));
  });
  std::vector<T> merged(n);
  auto at = [](std::vector<T>& v, std::size_t i) { return v.begin() + static_cast<std::ptrdiff_t>(i); };
  // Blocks 0+1 and 2+3 into `merged`, then the two halves back into `values`.
  tbb::parallel_for(std::size_t{0}, std::size_t{2}, [&](std::size_t h) {
    std::merge(at(values, cut[2 * h]), at(values, cut[2 * h + 1]), at(values, cut[2 * h + 1]), at(values, cut[2 * h + 2]),
               at(merged, cut[2 * h]));
  });
  std::merge(at(merged, 0), at(merged, cut[2]), at(merged, cut[2]), at(merged, n), values.begin());
}

}  // namespace ninety
