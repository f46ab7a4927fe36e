#include "coexplore/util/zeroed_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <span>
#include <string>

namespace coex {

namespace {

// The resident set of this process in bytes (Linux: /proc/self/statm, in pages).
[[maybe_unused]] long long resident_bytes() {
    std::ifstream statm("/proc/self/statm");
    long long total = 0, resident = 0;
    statm >> total >> resident;
    return resident * 4096;
}

enum class Kind : std::uint8_t { None = 0, Some = 1 };

}  // namespace

TEST(ZeroedArray, StartsAtZeroForNumbersAndEnums) {
    ZeroedArray<double> d(1000);
    ZeroedArray<int> i(1000);
    ZeroedArray<Kind> k(1000);
    ASSERT_EQ(d.size(), 1000u);
    for (std::size_t n = 0; n < 1000; ++n) {
        EXPECT_EQ(d[n], 0.0);
        EXPECT_EQ(i[n], 0);
        EXPECT_EQ(k[n], Kind::None);
    }
    EXPECT_TRUE(ZeroedArray<double>().empty());
    EXPECT_TRUE(ZeroedArray<double>(0).empty());
}

TEST(ZeroedArray, CopiesAndMovesTheValues) {
    ZeroedArray<double> a(5);
    for (std::size_t n = 0; n < 5; ++n) a[n] = 1.5 * static_cast<double>(n);
    ZeroedArray<double> b = a;  // a copy owns its own values
    b[2] = -1.0;
    EXPECT_EQ(a[2], 3.0);
    EXPECT_EQ(b[4], 6.0);
    ZeroedArray<double> c = std::move(b);
    EXPECT_EQ(c.size(), 5u);
    EXPECT_EQ(c[2], -1.0);
    EXPECT_TRUE(b.empty());  // NOLINT(bugprone-use-after-move): a moved-from array is empty
    a = c;
    EXPECT_EQ(a[2], -1.0);
    const std::span<const double> s = a;  // a contiguous range: the field's interfaces take spans
    EXPECT_EQ(s.size(), 5u);
    EXPECT_EQ(s[4], 6.0);
}

TEST(ZeroedArray, EnsureSizeKeepsTheValuesOfTheSameSizeAndZeroesANewOne) {
    ZeroedArray<int> a(10);
    a[3] = 7;
    EXPECT_FALSE(a.ensure_size(10));
    EXPECT_EQ(a[3], 7);
    EXPECT_TRUE(a.ensure_size(12));
    ASSERT_EQ(a.size(), 12u);
    for (const int v : a) EXPECT_EQ(v, 0);
    ZeroedArray<double> empty;
    EXPECT_TRUE(empty.ensure_size(5));
    EXPECT_EQ(empty.size(), 5u);
}

TEST(ZeroedArray, MapsOnlyThePagesItsCellsTouch) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's calloc maps what it allocates";
#else
    // 256 MB of doubles, of which one cell in each of 100 pages is written: the resident set
    // grows by those pages, not by the array (a std::vector would write all of it).
    const long long before = resident_bytes();
    ZeroedArray<double> a(32u << 20);
    for (std::size_t n = 0; n < 100; ++n) a[n * 512 * 7] = 1.0;
    const long long after = resident_bytes();
    EXPECT_LT(after - before, 16LL << 20) << "resident set grew by " << (after - before) << " bytes";
    EXPECT_EQ(a[512 * 7], 1.0);
    EXPECT_EQ(a[(32u << 20) - 1], 0.0);
#endif
}

}  // namespace coex
