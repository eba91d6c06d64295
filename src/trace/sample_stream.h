#pragma once

#include <cstdint>
#include <string>

#include "core/math.h"
#include "core/named_values.h"
#include "core/rng.h"
#include "core/sobol.h"

namespace glint {

enum class SamplerKind {
    kIndependent,  // PCG32 numbers, a stream per pixel and pass
    kSobol,        // shuffled, Owen-scrambled 2-D Sobol points, padded (Burley 2020)
};

inline constexpr NamedValue<SamplerKind> kSamplerNames[] = {
    {"sobol", SamplerKind::kSobol}, {"independent", SamplerKind::kIndependent}};

// The random numbers of one camera path: sample `index` (the pass) of a pixel. With kSobol each
// draw is a new dimension (pair) of its own shuffled and scrambled (0, 2)-sequence, so the
// samples of a pixel are stratified in every 1-D and 2-D projection at every power-of-two count,
// however many passes are rendered — progressive rendering and resuming stay exact. Both kinds
// depend only on (seed, pixel, index), never on the thread that draws them.
class SampleStream {
  public:
    GLINT_HD SampleStream(SamplerKind kind, uint64_t seed, uint64_t pixel, uint32_t index,
                          uint64_t pixels_per_pass)
        : kind_(kind),
          rng_(seed, uint64_t(index) * pixels_per_pass + pixel),
          pixel_seed_(hash32(uint32_t(pixel) ^ hash32(uint32_t(pixel >> 32) ^ uint32_t(seed) ^
                                                      hash32(uint32_t(seed >> 32))))),
          index_(index) {}

    GLINT_HD float next_1d() {
        if (kind_ == SamplerKind::kIndependent) return rng_.next_float();
        uint32_t seed = next_seed();
        uint32_t shuffled = nested_uniform_scramble(index_, seed);
        return to_float(nested_uniform_scramble(sobol_dimension0(shuffled), hash32(seed)));
    }
    GLINT_HD Vec2 next_2d() {
        if (kind_ == SamplerKind::kIndependent) {
            float x = rng_.next_float();
            return Vec2(x, rng_.next_float());
        }
        uint32_t seed = next_seed();
        uint32_t shuffled = nested_uniform_scramble(index_, seed);
        return Vec2(
            to_float(nested_uniform_scramble(sobol_dimension0(shuffled), hash32(seed ^ 1u))),
            to_float(nested_uniform_scramble(sobol_dimension1(shuffled), hash32(seed ^ 2u))));
    }

  private:
    GLINT_HD uint32_t next_seed() { return hash32(hash_combine(pixel_seed_, dimension_++)); }
    // 24 bits: the float is exact and below 1.
    GLINT_HD static float to_float(uint32_t x) { return float(x >> 8) * 0x1p-24f; }

    SamplerKind kind_;
    Rng rng_;
    uint32_t pixel_seed_;
    uint32_t index_;
    uint32_t dimension_ = 0;
};

}  // namespace glint
