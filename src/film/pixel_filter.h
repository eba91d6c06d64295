#pragma once

#include <string>

#include "core/math.h"
#include "core/named_values.h"

namespace glint {

// The reconstruction filter of the physically based integrators. Camera samples are drawn with
// the filter's own density around the pixel centre (filter importance sampling), so each sample
// weighs 1 and a pixel is the plain mean of its samples; light tracing splats each vertex into
// the pixels the filter reaches, with the filter's weights.
//   box: one pixel wide (the pixel's own square);
//   gaussian: σ = 0.5 pixel, truncated at a radius of 1.5 pixels, normalised;
//   point: every camera sample through the pixel centre, no anti-aliasing — how the rasterizer
//   samples, for images that must match it pixel for pixel (splats go to the nearest pixel).
enum class PixelFilter { kBox, kGaussian, kPoint };

inline constexpr NamedValue<PixelFilter> kPixelFilterNames[] = {
    {"box", PixelFilter::kBox},
    {"gaussian", PixelFilter::kGaussian},
    {"point", PixelFilter::kPoint}};

inline constexpr float kGaussianSigma = 0.5f, kGaussianRadius = 1.5f;

// The offset from the pixel centre, in pixels, distributed by the filter, for uniform u in
// [0, 1)²: each axis through the inverse of the filter's 1-D distribution (for the Gaussian a
// table of 1024 intervals, linearly interpolated), so stratified u gives stratified offsets.
Vec2 sample_filter_offset(PixelFilter filter, Vec2 u);

// The normalised 1-D filter weight at offset d pixels from a pixel centre (the 2-D weight is
// the product over x and y).
inline float filter_weight_1d(PixelFilter filter, float d) {
    if (filter != PixelFilter::kGaussian) return std::fabs(d) <= 0.5f ? 1.0f : 0.0f;
    if (std::fabs(d) > kGaussianRadius) return 0.0f;
    // ∫ over [−r, r] of the Gaussian is erf(r / (σ√2)).
    const float norm = std::erf(kGaussianRadius / (kGaussianSigma * std::sqrt(2.0f)));
    return std::exp(-0.5f * d * d / (kGaussianSigma * kGaussianSigma)) /
           (kGaussianSigma * std::sqrt(2.0f * kPi) * norm);
}

}  // namespace glint
