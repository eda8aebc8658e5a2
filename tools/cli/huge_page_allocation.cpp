// Large allocations of the program backed by transparent huge pages.
//
// Debian (and most distributions) leave transparent huge pages at
// "madvise": only memory that asks for them gets them. A million-triangle
// run allocates a few hundred megabytes in arrays of megabytes each (the
// file's bytes, positions, corner tables, the surface index), and on a
// virtual machine every first touch of a 4 KiB page is a costly fault
// (several microseconds: 30 ms to scatter three fresh 4 MB coordinate arrays
// of kiss 1M). So the program's operator new places every allocation of
// 2 MiB or more on a 2 MiB boundary and asks for huge pages on its whole
// 2 MiB-aligned part; smaller ones are left as they are (a huge page for
// them would only waste memory). Without the alignment, glibc's mapping
// starts anywhere in a huge page and the first and last partial huge pages
// of every block stay small: a 4 MB array got one huge page instead of two.
// Measured on kiss 1M: a 25 MB binary PLY read in 0.04 s instead of 0.06 s,
// the whole run 1.30 s instead of 1.43 s on two threads, with byte-identical
// output and a lower peak (250 MB instead of 253 MB: fewer half-used 4 KiB
// tails). The cost is the unused part of a touched huge page, under 2 MiB
// per block.
//
// Only the command-line program does this (a library must not replace its
// host's operator new); glibc's own switch, GLIBC_TUNABLES=
// glibc.malloc.hugetlb=1, asks for huge pages on every allocation, but
// without the alignment. The nothrow forms need no replacement: libstdc++'s
// call these.
//
// The program also fixes glibc's mmap threshold at 1 MiB. By default it
// moves: each time a mapped block is freed, blocks up to that size come from
// the heap afterwards, and a heap does not give freed memory back while
// anything above it lives. Set-up frees blocks of tens of megabytes (the
// file's bytes, the input arrays once the engine holds the mesh), so the
// passes' arrays of a few megabytes then filled the heap: kiss 1M peaked at
// 338 MB, and at 256 MB with the threshold fixed, in the same time
// (GLIBC_TUNABLES=glibc.malloc.mmap_threshold=1048576 does it elsewhere).
#include <sys/mman.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstdint>
#include <cstdlib>
#include <new>

// Under AddressSanitizer and ThreadSanitizer the sanitizer's allocator
// stands behind every form of new and delete and checks that they pair up;
// replacing some of the forms would make it see a mismatch (a nothrow new
// of its own freed by our delete), so those builds keep it.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define NINETY_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define NINETY_SANITIZED_ALLOCATOR 1
#endif
#endif

#ifndef NINETY_SANITIZED_ALLOCATOR
namespace {

#if defined(__GLIBC__)
// Before main, so every allocation of the run is under the fixed threshold.
const bool kMmapThresholdFixed = ::mallopt(M_MMAP_THRESHOLD, 1 << 20) == 1;
#endif

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kLargeAllocation = kHugePage;

void advise_huge_pages(void* block, std::size_t size) {
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + size) & ~(kHugePage - 1);
  // A refusal (no THP in this kernel) leaves ordinary pages: nothing to do.
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace

void* operator new(std::size_t size) {
  for (;;) {
    void* block = nullptr;
    if (size >= kLargeAllocation) {
      // free() takes a posix_memalign block as any other.
      if (::posix_memalign(&block, kHugePage, size) == 0) {
        advise_huge_pages(block, size);
        return block;
      }
    } else if ((block = std::malloc(size == 0 ? 1 : size))) {
      return block;
    }
    // As the standard operator new: the new-handler may free memory, else bad_alloc.
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* block) noexcept { std::free(block); }
void operator delete[](void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
void operator delete[](void* block, std::size_t) noexcept { std::free(block); }
#endif  // NINETY_SANITIZED_ALLOCATOR
