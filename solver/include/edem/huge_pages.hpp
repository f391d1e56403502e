// Large arrays on transparent huge pages. The hot loops stream a dozen arrays a step; with
// 4 KB pages each stream misses the TLB every 4 KB. At 1e6 bonded elements, glibc's
// malloc on huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) ran the same binary at
// 14.5-14.8 M element-steps/s on one thread against 13.2-13.7 M without (3 interleaved
// rounds). Where the kernel gives huge pages only on request (THP "madvise", Debian's
// default), an array here is reserved untouched, advised, and only then filled, so that
// its first touch maps 2 MB pages (336 MB of the 1e6 benchmark's 627 MB then are). Its
// first and last partial 2 MB stay on small pages. Elsewhere a no-op.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace edem {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Advises the whole 2 MB pages inside [p, p + bytes).
inline void advise_huge_pages([[maybe_unused]] void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto a = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) / kHugePage * kHugePage;
  const auto e = (reinterpret_cast<std::uintptr_t>(p) + bytes) / kHugePage * kHugePage;
  if (e > a) madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);  // advice: may fail
#endif
}

// Capacity for n elements in fresh, advised memory (v's contents are dropped): arrays of
// a few huge pages or more.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t n) {
  v = std::vector<T>();
  v.reserve(n);
  if (n * sizeof(T) >= 4 * kHugePage) advise_huge_pages(v.data(), n * sizeof(T));
}

// v's contents moved into advised memory (arrays of a few huge pages or more).
template <class T>
void move_to_huge_pages(std::vector<T>& v) {
  if (v.size() * sizeof(T) < 4 * kHugePage) return;
  std::vector<T> w;
  reserve_on_huge_pages(w, v.size());
  w.assign(v.begin(), v.end());
  v.swap(w);
}

}  // namespace edem
