// The arrays the step streams, on transparent huge pages. The hot loops stream a dozen
// arrays a step; with 4 KB pages each stream misses the TLB every 4 KB. At 1e6 bonded
// elements, glibc's malloc on huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) ran the
// same binary at 14.5-14.8 M element-steps/s on one thread against 13.2-13.7 M without
// (3 interleaved rounds), though it left more than a third of the arrays on small pages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace edem {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Smaller blocks start on a cache line (operator new gives 16 bytes): a 32-byte row of the
// 3-D loops (an entry, a third of an element's sums) then never straddles two lines, as
// half of them did. Measured: BM_Settling3D/10000/1 2 to 4 % faster (interleaved runs).
inline constexpr std::size_t kLine = 64;

// Under AddressSanitizer the arrays come from operator new, where it guards their ends.
#if defined(__SANITIZE_ADDRESS__)
#define EDEM_HUGE_PAGE_MAPPINGS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EDEM_HUGE_PAGE_MAPPINGS 0
#endif
#endif
#if !defined(EDEM_HUGE_PAGE_MAPPINGS) && defined(__linux__) && defined(MADV_HUGEPAGE)
#define EDEM_HUGE_PAGE_MAPPINGS 1
#endif

// An allocator for the arrays the step streams: blocks of 2 MB or more come from their own
// mapping, aligned to 2 MB and advised before anything touches them, so that the kernel
// backs them with huge pages from the first byte to the last (where THP is on request,
// Debian's default). glibc's malloc gives such blocks from its heap, on small pages, once
// a large block has been freed (its mmap threshold grows to 32 MB), and otherwise from a
// mapping whose first and last partial 2 MB stay on small pages. Smaller blocks, and
// other systems, use operator new.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  static std::size_t mapped_bytes(std::size_t n) {
    return (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
  }
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
#if EDEM_HUGE_PAGE_MAPPINGS
    if (n * sizeof(T) >= kHugePage) {
      const std::size_t bytes = mapped_bytes(n);
      void* p = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      // Keep the 2 MB-aligned part only.
      auto* base = static_cast<char*>(p);
      const auto at = reinterpret_cast<std::uintptr_t>(base);
      const std::size_t head = (kHugePage - at % kHugePage) % kHugePage;
      if (head > 0) munmap(base, head);
      munmap(base + head + bytes, kHugePage - head);
      madvise(base + head, bytes, MADV_HUGEPAGE);  // advice: may fail
      return reinterpret_cast<T*>(base + head);
    }
#endif
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kLine}));
  }
  void deallocate(T* p, [[maybe_unused]] std::size_t n) noexcept {
#if EDEM_HUGE_PAGE_MAPPINGS
    if (n * sizeof(T) >= kHugePage) {
      munmap(p, mapped_bytes(n));
      return;
    }
#endif
    ::operator delete (p, std::align_val_t{kLine});
  }
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

// A contiguous array of the hot loops.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

// What a vector holds in memory (its capacity), for the runs' memory figures.
template <class T, class A>
std::size_t bytes_held(const std::vector<T, A>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace edem
