// Self-test of the TSan set-up (scripts/tsan/, scripts/tsan.supp), run by
// scripts/ci_sanitizers.sh. "clean": data written before TBB loops and read
// in their bodies, on four threads, must give no report; "race": the same
// with the bodies also adding to one shared variable must give one. So the
// annotations and suppressions neither leave TBB's synchronisation unseen nor
// hide races between bodies. "stack": the caller's locals written right
// after each loop, where TBB's root and context were, must race with nothing
// (run without suppressions; scripts/ci_sanitizers.sh looks for reports
// whose main-thread access is in write_where_the_loop_was).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <functional>
#include <vector>

// Fills the frames the last loop left, as the caller's next locals would.
__attribute__((noinline)) void write_where_the_loop_was() {
  long locals[1024];
  for (unsigned i = 0; i < 1024; ++i) locals[i] = i;
  asm volatile("" : : "r"(locals) : "memory");
}

int main(int argc, char** argv) {
  const bool race = argc > 1 && std::strcmp(argv[1], "race") == 0;
  const bool stack = argc > 1 && std::strcmp(argv[1], "stack") == 0;
  std::vector<long> data(100000, 1);
  long shared = 0, total = 0;
  const tbb::global_control four_threads(tbb::global_control::max_allowed_parallelism, 4);
  tbb::task_arena(4).execute([&] {
    for (int round = 0; round < 10; ++round) {
      data[static_cast<std::size_t>(round)] = round;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, data.size(), 256),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          long s = 0;
                          for (std::size_t i = r.begin(); i != r.end(); ++i) s += data[i];
                          if (race) shared += s;
                        });
      if (stack) write_where_the_loop_was();
      tbb::parallel_for(0, 100, [&](int b) { data[static_cast<std::size_t>(b) * 1000] += 1; });
      total += tbb::parallel_reduce(
          tbb::blocked_range<std::size_t>(0, data.size(), 1000), 0L,
          [&](const tbb::blocked_range<std::size_t>& r, long n) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) n += data[i];
            return n;
          },
          std::plus<long>());
    }
  });
  return total > 0 && shared >= 0 ? 0 : 1;
}
