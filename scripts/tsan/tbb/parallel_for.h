// For the ThreadSanitizer build only (scripts/ci_sanitizers.sh puts
// scripts/tsan/ first on the include path, so the project's
// <tbb/parallel_for.h> and <tbb/parallel_reduce.h> are these files). TBB is a
// Debian binary, not instrumented: how it hands work to its threads (its own
// atomics and task pool) is invisible to TSan, which then reports every write
// before a parallel loop and read in its body as a race. These overloads (for
// blocked ranges and index ranges, more specialized than TBB's, so the
// project's calls pick them) state TBB's documented guarantees to TSan and no
// more: what precedes the call happens before every body; every body happens
// before the call returns; a body copied by the thread that split a task is
// published before it runs. Bodies of one call get no order among
// themselves, so races between them are still reported.
#pragma once
#include <oneapi/tbb/parallel_for.h>

extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);

namespace tbb {
inline namespace v1 {
namespace tsan_detail {

// Addresses only, as TSan synchronisation objects.
inline void release(const void* address) { __tsan_release(const_cast<void*>(address)); }
inline void acquire(const void* address) { __tsan_acquire(const_cast<void*>(address)); }

// TBB keeps a loop's root (wait_node) and context in the frames of the thread
// that called it, and the thread that finishes the last part still touches
// them (fold_tree) after its body, past the `join` release below. After the
// call those frames are dead, and the caller's next locals at that depth
// looked to TSan like a race with that thread (seen in CI: a corner position
// written on the main thread against TBB's earlier read there; the
// suppressions catch it only while TSan can still restore that thread's
// stack). The last thing that thread does there is count the root's wait
// down, an atomic TSan sees as a release at its address; so the caller
// acquires every word of the frames its call left (kLoopFrames deep, far
// more than TBB's few hundred bytes), which orders all of that bookkeeping
// before whatever the caller does next.
constexpr unsigned kLoopFrames = 4096;
__attribute__((noinline)) inline void acquire_dead_frames() {
  const char* below = static_cast<const char*>(__builtin_frame_address(0));
  for (const char* word = below - kLoopFrames; word < below; word += sizeof(void*)) acquire(word);
}

// A call's body as TBB copies it into its tasks: each copy is released at its
// own address once made (the first right before the call) and acquired there
// before it is read, to be copied again or run; every run then releases `join`.
template <typename Body>
struct PublishedBody {
  const Body* body;
  const char* join;
  PublishedBody(const Body& b, const char& j) : body(&b), join(&j) { release(this); }
  PublishedBody(const PublishedBody& other) : body(nullptr), join(nullptr) {
    acquire(&other);
    body = other.body, join = other.join;
    release(this);
  }
  PublishedBody& operator=(const PublishedBody&) = delete;
  template <typename Range>
  void operator()(const Range& part) const {
    acquire(this);
    (*body)(part);
    release(join);
  }
};

template <typename Index, typename Function>
void index_for(Index first, Index last, const Function& f);

// Not inlined, so TBB's frames for the call lie below the caller's.
template <typename Index, typename Body>
__attribute__((noinline)) void run_loop(const blocked_range<Index>& range, const PublishedBody<Body>& body) {
  detail::d1::parallel_for(range, body);
}

}  // namespace tsan_detail

template <typename Index, typename Body>
void parallel_for(const blocked_range<Index>& range, const Body& body) {
  const char join = 0;
  tsan_detail::run_loop(range, tsan_detail::PublishedBody<Body>(body, join));
  tsan_detail::acquire(&join);
  tsan_detail::acquire_dead_frames();
}

// The index form, parallel_for(first, last, f), through the one above: an
// overload per index type, more specialized than TBB's template.
template <typename F> void parallel_for(int first, int last, const F& f) { tsan_detail::index_for(first, last, f); }
template <typename F> void parallel_for(long first, long last, const F& f) { tsan_detail::index_for(first, last, f); }
template <typename F> void parallel_for(long long first, long long last, const F& f) { tsan_detail::index_for(first, last, f); }
template <typename F> void parallel_for(unsigned first, unsigned last, const F& f) { tsan_detail::index_for(first, last, f); }
template <typename F> void parallel_for(unsigned long first, unsigned long last, const F& f) { tsan_detail::index_for(first, last, f); }
template <typename F> void parallel_for(unsigned long long first, unsigned long long last, const F& f) {
  tsan_detail::index_for(first, last, f);
}

template <typename Index, typename Function>
void tsan_detail::index_for(Index first, Index last, const Function& f) {
  if (last <= first) return;
  tbb::parallel_for(blocked_range<Index>(first, last), [&f](const blocked_range<Index>& part) {
    for (Index i = part.begin(); i != part.end(); ++i) f(i);
  });
}

}  // namespace v1
}  // namespace tbb
