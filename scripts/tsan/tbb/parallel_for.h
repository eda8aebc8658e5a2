// For the ThreadSanitizer build only (scripts/ci_sanitizers.sh puts
// scripts/tsan/ first on the include path): <tbb/parallel_for.h> plus what
// TSan cannot see by itself. TBB is a Debian binary, not instrumented, so the
// hand-off of work to its threads (through its own atomics) is invisible to
// TSan, which then reports every write before a parallel_for and read in its
// body as a race. This overload for blocked ranges (more specialized than
// TBB's, so the project's calls pick it) states TBB's documented guarantee
// and no more: all that precedes the call happens before every body, and
// every body happens before the call returns. Bodies of one call get no
// order among themselves, so races between them are still reported.
#pragma once
#include <oneapi/tbb/parallel_for.h>

extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);

namespace tbb {
inline namespace v1 {

template <typename Value, typename Body>
void parallel_for(const blocked_range<Value>& range, const Body& body) {
  char fork = 0, join = 0;  // two addresses, as TSan synchronisation objects
  __tsan_release(&fork);
  detail::d1::parallel_for(range, [&](const blocked_range<Value>& part) {
    __tsan_acquire(&fork);
    body(part);
    __tsan_release(&join);
  });
  __tsan_acquire(&join);
}

}  // namespace v1
}  // namespace tbb
