// Large allocations of the program backed by transparent huge pages.
//
// Debian (and most distributions) leave transparent huge pages at
// "madvise": only memory that asks for them gets them. A million-triangle
// run allocates a few hundred megabytes in arrays of megabytes each (the
// file's bytes, positions, corner tables, the surface index), and on a
// virtual machine every first touch of a 4 KiB page is a costly fault
// (a huge page's fault costs far less per byte; see docs/benchmarks.md,
// "Why the code is as it is", huge pages). So the program's operator new
// gives every allocation of 1 MiB or more (those glibc maps anyway, see
// below) whole huge pages: the block starts on a 2 MiB boundary, is rounded
// up to whole huge pages, and asks for huge pages on all of it. Asking only
// for the 2 MiB-aligned part of an ordinary block, as before, left a
// block's first and last partial huge pages small (a 4 MB coordinate array
// got one huge page of two) and blocks under 4 MiB without any, so most
// faults stayed.
// The cost is the unused end of a block's last huge page, under 2 MiB per
// live block, a few percent of the peak. Smaller blocks are left as they
// are (a huge page for them would only waste memory).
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
// passes' arrays of a few megabytes then filled the heap, raising the peak
// by a third at the same speed (GLIBC_TUNABLES=
// glibc.malloc.mmap_threshold=1048576 does it elsewhere).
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

constexpr std::size_t kHugePage = std::size_t(2) << 20;
// glibc maps blocks from this size on (fixed below); these get huge pages.
constexpr std::size_t kLargeAllocation = std::size_t(1) << 20;

#if defined(__GLIBC__)
// Before main, so every allocation of the run is under the fixed threshold.
const bool kMmapThresholdFixed = ::mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLargeAllocation)) == 1;
#endif

std::size_t whole_huge_pages(std::size_t size) { return (size + kHugePage - 1) & ~(kHugePage - 1); }

// block is on a huge-page boundary and whole_huge_pages(size) long.
void advise_huge_pages(void* block, std::size_t size) {
  // A refusal (no THP in this kernel) leaves ordinary pages: nothing to do.
  ::madvise(block, whole_huge_pages(size), MADV_HUGEPAGE);
}

}  // namespace

void* operator new(std::size_t size) {
  for (;;) {
    void* block = nullptr;
    if (size >= kLargeAllocation && size <= SIZE_MAX - kHugePage) {
      // free() takes a posix_memalign block as any other.
      if (::posix_memalign(&block, kHugePage, whole_huge_pages(size)) == 0) {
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
