// The hot arrays' allocator (huge_pages.hpp): blocks of 2 MB or more start on a 2 MB
// boundary (where it maps them itself), hold what is written, and grow and shrink like
// any std::vector; smaller ones come from operator new, on a cache line.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/huge_pages.hpp"

namespace edem {
namespace {

TEST(HugePages, LargeArraysStartOnA2MbBoundaryAndKeepTheirContents) {
  HugeVector<double> a(700'000);  // 5.6 MB
#if EDEM_HUGE_PAGE_MAPPINGS
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % kHugePage, 0u);
#endif
  std::iota(a.begin(), a.end(), 0.0);
  for (int k = 0; k < 3; ++k) a.resize(a.size() * 2, -1.0);  // moved between mappings
  ASSERT_EQ(a.size(), 5'600'000u);
  for (std::size_t i = 0; i < 700'000; i += 997) ASSERT_EQ(a[i], static_cast<double>(i));
  EXPECT_EQ(a.back(), -1.0);
#if EDEM_HUGE_PAGE_MAPPINGS
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % kHugePage, 0u);
#endif
  a.resize(10);
  a.shrink_to_fit();  // down to operator new
  EXPECT_EQ(a[9], 9.0);
  HugeVector<int> small(100, 7);
  EXPECT_EQ(std::accumulate(small.begin(), small.end(), 0), 700);
}

// malloc's 16-byte blocks would leave half of the 3-D loops' 32-byte rows across two
// cache lines: every small block starts on a line, whatever its size or what came before.
TEST(HugePages, SmallArraysStartOnACacheLine) {
  std::vector<HugeVector<char>> blocks;
  for (std::size_t n = 1; n < 5000; n = n * 3 + 1) {
    blocks.emplace_back(n, 'a');
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(blocks.back().data()) % kLine, 0u) << n;
  }
  HugeVector<double> grown;
  for (int k = 0; k < 1000; ++k) {
    grown.push_back(k);
    ASSERT_EQ(reinterpret_cast<std::uintptr_t>(grown.data()) % kLine, 0u) << k;
  }
  EXPECT_EQ(grown[999], 999.0);
}

}  // namespace
}  // namespace edem
