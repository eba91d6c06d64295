#pragma once

#include <cstdint>

#include "core/hd.h"

namespace glint {

// PCG32 (O'Neill 2014): small state, good statistics, and independent streams, so every pixel
// (and later every pass) gets its own sequence and the image does not depend on scheduling.
class Rng {
public:
    GLINT_HD Rng(uint64_t seed, uint64_t stream) {
        increment_ = (stream << 1u) | 1u;
        state_ = 0;
        next_u32();
        state_ += seed;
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
    uint64_t state_;
    uint64_t increment_;
};

}  // namespace glint
