#pragma once

#include <string>

#include "core/math.h"
#include "core/rng.h"

namespace glint {

// The reconstruction filter of the physically based integrators. Camera samples are drawn with
// the filter's own density around the pixel centre (filter importance sampling), so each sample
// weighs 1 and a pixel is the plain mean of its samples; light tracing splats each vertex into
// the pixels the filter reaches, with the filter's weights.
//   box: one pixel wide (the pixel's own square);
//   gaussian: σ = 0.5 pixel, truncated at a radius of 1.5 pixels, normalised.
enum class PixelFilter { kBox, kGaussian };

PixelFilter parse_pixel_filter(const std::string& name, const std::string& file = "",
                               const std::string& place = "--filter");

inline constexpr float kGaussianSigma = 0.5f, kGaussianRadius = 1.5f;

// An offset from the pixel centre, in pixels, distributed by the filter.
inline Vec2 sample_filter_offset(PixelFilter filter, Rng& rng) {
    if (filter == PixelFilter::kBox) return Vec2(rng.next_float() - 0.5f, rng.next_float() - 0.5f);
    auto truncated_normal = [&] {
        for (;;) {  // Box–Muller, rejecting the tail beyond the radius (about 0.3% of draws)
            float u1 = 1.0f - rng.next_float(), u2 = rng.next_float();
            float x = kGaussianSigma * std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * kPi * u2);
            if (std::fabs(x) <= kGaussianRadius) return x;
        }
    };
    float x = truncated_normal();
    return Vec2(x, truncated_normal());
}

// The normalised 1-D filter weight at offset d pixels from a pixel centre (the 2-D weight is
// the product over x and y).
inline float filter_weight_1d(PixelFilter filter, float d) {
    if (filter == PixelFilter::kBox) return std::fabs(d) <= 0.5f ? 1.0f : 0.0f;
    if (std::fabs(d) > kGaussianRadius) return 0.0f;
    // ∫ over [−r, r] of the Gaussian is erf(r / (σ√2)).
    const float norm = std::erf(kGaussianRadius / (kGaussianSigma * std::sqrt(2.0f)));
    return std::exp(-0.5f * d * d / (kGaussianSigma * kGaussianSigma)) /
           (kGaussianSigma * std::sqrt(2.0f * kPi) * norm);
}

}  // namespace glint
