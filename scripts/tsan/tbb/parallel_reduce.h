// <tbb/parallel_reduce.h> for the ThreadSanitizer build: see parallel_for.h.
#pragma once
#include <oneapi/tbb/parallel_reduce.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

#include "tbb/parallel_for.h"

namespace tbb {
inline namespace v1 {

// The functional form, parallel_reduce(range, identity, body, reduction),
// run as a parallel_for above (so with the same guarantees stated to TSan)
// whose parts are then combined in range order, which the associativity
// that TBB asks of a reduction makes the same result. (TBB's own reduction
// tree passes partial results between threads in ways TSan cannot follow.)
template <typename Index, typename Value, typename RealBody, typename Reduction>
Value parallel_reduce(const blocked_range<Index>& range, const Value& identity, const RealBody& real_body,
                      const Reduction& reduction) {
  std::mutex mutex;
  std::vector<std::pair<Index, Value>> parts;
  tbb::parallel_for(range, [&](const blocked_range<Index>& part) {
    Value value = real_body(part, identity);
    const std::lock_guard<std::mutex> lock(mutex);
    parts.emplace_back(part.begin(), std::move(value));
  });
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Value result = identity;
  for (const auto& part : parts) result = reduction(result, part.second);
  return result;
}

}  // namespace v1
}  // namespace tbb
