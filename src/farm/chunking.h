#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "film/share_set.h"

namespace glint {

// Takes the next chunk off `pending`: guided (what is left over twice the workers, at least
// min_chunk shares, at most max_chunk), so that the first chunks are large, the last ones small,
// and fast workers take more.
ShareSet take_chunk(ShareSet& pending, int workers, uint32_t max_chunk, uint32_t min_chunk = 1);

// What chunks cost, learnt as they come back: a share's rendering on a rank, and a chunk's
// collection at rank 0 (its film received and added). Collection is serial, so with many ranks
// a chunk must be large enough that rank 0 is not where the farm waits (bench/README.md).
class ChunkCosts {
  public:
    void learn(double share_seconds, double collect_seconds);
    // The fewest shares per chunk that keep rank 0 at most half busy collecting from `workers`,
    // but no more than a job of `shares` gives every worker: past that, rank 0 is the bottleneck
    // whatever the chunks (a reduction tree would not be; bench/README.md).
    uint32_t min_chunk(int workers, uint64_t shares) const;

  private:
    double share_ = 0.0, collect_ = 0.0;
};

// A chunk on the wire: its ranges' count, then the ranges.
std::string ranges_bytes(const ShareSet& chunk);
// The ranges at the start of `bytes`, which is left at what follows; throws std::runtime_error
// for anything but well-formed ranges (a message between glint's own ranks).
ShareSet read_ranges(std::string_view& bytes);

}  // namespace glint
