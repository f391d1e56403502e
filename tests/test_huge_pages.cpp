// The hot arrays' allocator (huge_pages.hpp): blocks of 2 MB or more start on a 2 MB
// boundary (where it maps them itself), hold what is written, and grow and shrink like
// any std::vector; smaller ones come from operator new.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "edem/huge_pages.hpp"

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

}  // namespace
}  // namespace edem
