#pragma once

#include <cstdint>

#include "core/hd.h"

namespace glint {

// The first two dimensions of the Sobol sequence, a (0, 2)-sequence in base 2: every aligned
// block of 2^k consecutive points puts one point in each of the 2^k elementary intervals of any
// shape. Values are 32-bit fixed point in [0, 1).
GLINT_HD inline uint32_t reverse_bits(uint32_t x) {
    x = (x << 16) | (x >> 16);
    x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
    return x;
}

GLINT_HD inline uint32_t sobol_dimension0(uint32_t index) { return reverse_bits(index); }

namespace sobol_detail {

// The second dimension's generator matrix applied four index bits at a time: kNibbles[k][n] is
// the XOR of the direction numbers v_{4k+j} (v_0 = 2^31, v_{j+1} = v_j ^ (v_j >> 1)) for the set
// bits j of n.
struct NibbleTables {
    uint32_t table[8][16];
    constexpr NibbleTables() : table{} {
        uint32_t v[32] = {};
        v[0] = 1u << 31;
        for (int j = 1; j < 32; ++j) v[j] = v[j - 1] ^ (v[j - 1] >> 1);
        for (int k = 0; k < 8; ++k)
            for (uint32_t n = 0; n < 16; ++n)
                for (int j = 0; j < 4; ++j)
                    if (n & (1u << j)) table[k][n] ^= v[4 * k + j];
    }
};
inline constexpr NibbleTables kNibbles{};

}  // namespace sobol_detail

// The same points bit by bit, from the generator matrix's columns v[j] = v[j−1] ^ (v[j−1] >> 1):
// what device code uses, since the host's table has no copy on a GPU.
GLINT_HD inline uint32_t sobol_dimension1_by_bits(uint32_t index) {
    uint32_t result = 0, column = 1u << 31;
    for (; index; index >>= 1, column ^= column >> 1)
        if (index & 1u) result ^= column;
    return result;
}

GLINT_HD inline uint32_t sobol_dimension1(uint32_t index) {
#if defined(__CUDA_ARCH__)
    return sobol_dimension1_by_bits(index);
#else
    uint32_t result = 0;
    for (int k = 0; index; ++k, index >>= 4) result ^= sobol_detail::kNibbles.table[k][index & 15u];
    return result;
#endif
}

// Owen's nested uniform scrambling, approximated by Laine and Karras's hash as Burley (2020,
// "Practical Hash-based Owen Scrambling") does it: each bit is flipped depending on the bits
// above it, so stratification is kept and the points are randomised.
GLINT_HD inline uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
    x = reverse_bits(x);
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return reverse_bits(x);
}

GLINT_HD inline uint32_t hash_combine(uint32_t seed, uint32_t v) {
    return seed ^ (v + 0x9e3779b9u + (seed << 6) + (seed >> 2));
}

// A 32-bit hash with good avalanche (Wellons's lowbias32), for deriving per-pixel seeds.
GLINT_HD inline uint32_t hash32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

}  // namespace glint
