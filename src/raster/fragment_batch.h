#pragma once

#include <cstdint>

#include "core/vector_clones.h"
#include "raster/shader.h"
#include "raster/triangle_pixels.h"

namespace glint {

// Fragments of one triangle shaded together, structure of arrays: the loops over a batch's
// lanes are what the compiler turns into SIMD instructions, so a shader that can shade a
// batch (see below) pays for its square roots and divisions once per few pixels. Every lane
// computes with exactly the operations, in the order, of the one-fragment pixel function, so
// that both give the same bits. Lanes past `count` repeat a real fragment.
inline constexpr int kBatch = 16;

struct FragmentBatch {
    int count;
    bool front_facing;
    alignas(64) float v[kMaxVaryings][kBatch];  // the interpolated varyings, lane by lane
};

struct ColorBatch {
    alignas(64) float r[kBatch];
    alignas(64) float g[kBatch];
    alignas(64) float b[kBatch];
};

// A shader may shade whole batches of opaque fragments, with `bool shades_batches() const` (for
// this draw: a shader may do so only for some materials), `void pixels(const FragmentBatch&,
// ColorBatch&) const`, the colours its pixel function would give, and `uint32_t
// batch_varyings() const`, the varyings pixels() reads (bit k: varying k), the only ones
// interpolated for it. The rasterizer uses it for the draws it shades deferred (those that do
// not use derivatives).
template <typename S>
concept BatchShader = Shader<S> &&
    requires(const S& shader, const FragmentBatch& in, ColorBatch& out) {
    { shader.shades_batches() } -> std::same_as<bool>;
    { shader.batch_varyings() } -> std::same_as<uint32_t>;
    shader.pixels(in, out);
};

// Bits first … first + count − 1.
constexpr uint32_t varying_bits(int first, int count) { return ((1u << count) - 1u) << first; }

template <Shader S>
bool shades_batches(const S& shader) {
    if constexpr (BatchShader<S>)
        return shader.shades_batches() && !uses_derivatives(shader);
    else
        return false;
}

// The varyings in `used` (bit k: varying k) at barycentrics (b0, b1) of each lane, as
// shade_pixel interpolates them; the others are left as they are.
template <int kVaryings>
GLINT_VECTOR_CLONES void interpolate_batch(const TriangleEdges& t, const float* varyings_over_w,
                                           const float* b0, const float* b1, uint32_t used,
                                           FragmentBatch& out) {
    alignas(64) float b2[kBatch], to_perspective[kBatch];
    for (int i = 0; i < kBatch; ++i) {
        b2[i] = 1.0f - b0[i] - b1[i];
        to_perspective[i] = 1.0f / (b0[i] * t.inv_w[0] + b1[i] * t.inv_w[1] + b2[i] * t.inv_w[2]);
    }
    const float* v0 = varyings_over_w;
    const float* v1 = v0 + kVaryings;
    const float* v2 = v1 + kVaryings;
    for (int k = 0; k < kVaryings; ++k)
        if (used >> k & 1u)
            for (int i = 0; i < kBatch; ++i)
                out.v[k][i] = (b0[i] * v0[k] + b1[i] * v1[k] + b2[i] * v2[k]) * to_perspective[i];
}

}  // namespace glint
