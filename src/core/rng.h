#pragma once

#include <cstdint>

#include "core/hd.h"

namespace glint {

// PCG32 (O'Neill 2014): small state, good statistics, and independent streams, so every pixel
// (and later every pass) gets its own sequence and the image does not depend on scheduling.
class Rng {
  public:
    // Seed and stream go through a mixing function first: neighbouring pixels use neighbouring
    // stream numbers, and raw PCG seeding gives such streams correlated first outputs.
    GLINT_HD Rng(uint64_t seed, uint64_t stream) {
        increment_ = (mix(stream) << 1u) | 1u;
        state_ = 0;
        next_u32();
        state_ += mix(seed ^ mix(stream + 0x9E3779B97F4A7C15ull));
        next_u32();
    }

    GLINT_HD uint32_t next_u32() {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ull + increment_;
        auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
    }

    // Uniform in [0, 1): 24 random bits, so the result is never rounded up to 1.
    GLINT_HD float next_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }

  private:
    // SplitMix64's finaliser (Steele et al. 2014): a bijection that scrambles every bit.
    GLINT_HD static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    uint64_t state_;
    uint64_t increment_;
};

}  // namespace glint
