#include "farm/chunking.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace glint {
namespace {

TEST(FarmChunks, GuidedChunksShrinkAndCoverTheJobOnce) {
    ShareSet pending = ShareSet::all(100), taken;
    std::vector<uint64_t> sizes;
    while (!pending.empty()) {
        const ShareSet chunk = take_chunk(pending, 4, 1u << 30);
        EXPECT_FALSE(taken.intersects(chunk));
        taken.insert(chunk);
        sizes.push_back(chunk.count());
    }
    EXPECT_EQ(taken, ShareSet::all(100));
    EXPECT_EQ(sizes.front(), 12u);  // 100 over twice 4 workers
    EXPECT_EQ(sizes.back(), 1u);
    for (size_t i = 1; i < sizes.size(); ++i) EXPECT_LE(sizes[i], sizes[i - 1]);
    // A floor and a ceiling on the size; the last chunk is what is left.
    pending = ShareSet::all(10);
    EXPECT_EQ(take_chunk(pending, 4, 3, 1).count(), 1u);
    EXPECT_EQ(take_chunk(pending, 1, 3, 1).count(), 3u);
    EXPECT_EQ(take_chunk(pending, 4, 100, 5).count(), 5u);
    EXPECT_EQ(take_chunk(pending, 4, 100, 5).count(), 1u);
}

TEST(FarmChunks, CollectionCostsSetTheSmallestChunk) {
    ChunkCosts costs;
    EXPECT_EQ(costs.min_chunk(64, 10000), 1u);  // nothing learnt yet
    costs.learn(1.5, 0.6);  // a share renders in 1.5 s, rank 0 collects a film in 0.6 s
    EXPECT_EQ(costs.min_chunk(8, 10000), 7u);  // ⌈2 · 8 · 0.6 / 1.5⌉
    EXPECT_EQ(costs.min_chunk(64, 10000), 52u);
    EXPECT_EQ(costs.min_chunk(64, 1000), 15u);  // no more than the job gives every worker
}

TEST(FarmChunks, RangesCrossTheWireAndGarbageIsRefused) {
    const ShareSet chunk = ShareSet::interleaved(3, 40, 2, 5);
    std::string bytes = ranges_bytes(chunk) + "rest";
    std::string_view view = bytes;
    EXPECT_EQ(read_ranges(view), chunk);
    EXPECT_EQ(view, "rest");
    const std::string range = ranges_bytes(ShareSet::range(4, 6)).substr(4);  // 8 bytes
    const std::string too_short = std::string("\x05\0\0\0", 4) + range;       // says 5, holds 1
    const std::string repeated = std::string("\x02\0\0\0", 4) + range + range;
    for (const std::string& bad : {std::string("ab"), too_short, repeated}) {
        std::string_view v = bad;
        EXPECT_THROW(read_ranges(v), std::runtime_error);
    }
}

}  // namespace
}  // namespace glint
