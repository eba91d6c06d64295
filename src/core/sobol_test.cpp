#include "core/sobol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace glint {
namespace {

// The bit-by-bit loop (what device code runs) is the oracle of the table-driven version, and both
// give the textbook's first points.
TEST(Sobol, TablesMatchTheDirectionNumbers) {
    for (uint32_t i : {0u, 1u, 2u, 3u, 7u, 255u, 4096u, 65535u, 0x12345678u, 0xffffffffu})
        EXPECT_EQ(sobol_dimension1(i), sobol_dimension1_by_bits(i)) << i;
    EXPECT_EQ(sobol_dimension1(1), 1u << 31);
    EXPECT_EQ(sobol_dimension1(2), 3u << 30);  // 0.75
}

// Every aligned block of 2^k points is a (0, k, 2)-net: one point in each of the 2^k intervals
// of every shape 2^-a × 2^-(k-a), also after Owen scrambling and index shuffling.
TEST(Sobol, ScrambledShuffledPointsStayANet) {
    const int k = 8, n = 1 << k;
    for (uint32_t seed : {0u, 12345u}) {
        std::vector<uint32_t> x(n), y(n);
        for (uint32_t i = 0; i < uint32_t(n); ++i) {
            uint32_t shuffled = seed ? nested_uniform_scramble(i, seed) : i;
            x[i] = seed ? nested_uniform_scramble(sobol_dimension0(shuffled), hash32(seed))
                        : sobol_dimension0(shuffled);
            y[i] = seed ? nested_uniform_scramble(sobol_dimension1(shuffled), hash32(seed + 1))
                        : sobol_dimension1(shuffled);
        }
        for (int a = 0; a <= k; ++a) {
            std::vector<int> count(n, 0);
            for (int i = 0; i < n; ++i) {
                uint32_t cx = a ? x[size_t(i)] >> (32 - a) : 0,
                         cy = a < k ? y[size_t(i)] >> (32 - (k - a)) : 0;
                ++count[size_t((cx << (k - a)) | cy)];
            }
            EXPECT_TRUE(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; }))
                << "seed " << seed << ", intervals 2^-" << a << " x 2^-" << (k - a);
        }
    }
}

}  // namespace
}  // namespace glint
