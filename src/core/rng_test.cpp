#include "core/rng.h"

#include <gtest/gtest.h>

#include <set>

namespace glint {
namespace {

TEST(Rng, FloatsLieInTheHalfOpenUnitInterval) {
    Rng rng(7, 3);
    double sum = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        float f = rng.next_float();
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
        sum += f;
    }
    // The mean of n uniform samples has standard deviation 1/sqrt(12 n) ≈ 0.0009.
    EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(Rng, StreamsAndSeedsDiffer) {
    std::set<uint32_t> firsts;
    for (uint64_t stream = 0; stream < 64; ++stream) firsts.insert(Rng(1, stream).next_u32());
    EXPECT_EQ(firsts.size(), 64u);
    EXPECT_NE(Rng(1, 0).next_u32(), Rng(2, 0).next_u32());
}

TEST(Rng, SameSeedAndStreamRepeat) {
    Rng a(42, 9), b(42, 9);
    for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u32(), b.next_u32());
}

}  // namespace
}  // namespace glint
