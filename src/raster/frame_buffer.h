#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "film/image.h"

namespace glint {

// Multisampling's most samples per pixel (msaa.h); every count is a power of two.
inline constexpr int kMaxMsaaSamples = 8;

struct GBuffer;

// The rasterizer's render target: linear colour and, per pixel, 1/w of the nearest fragment so
// far (0: nothing drawn). 1/w is affine in screen space like a z buffer's depth, and a float of
// it keeps the same relative precision at every distance, where [0, 1] depth keeps almost none
// far from the near plane — the reversed-Z buffer with its far plane at infinity. Orthographic
// frames, where w is 1, hold their depth key instead (DepthKey: larger is nearer, 0 nothing).
//
// With several samples per pixel (MSAA), depth and colour are kept per sample, plane after
// plane (sample s of pixel p at s · pixel_count() + p); `color` is then the resolved frame, the
// mean of each pixel's samples in linear light, which the rasterizer writes tile by tile.
struct FrameBuffer {
    Image color;
    std::vector<float> inverse_w;
    std::vector<Color> sample_color;  // empty with one sample
    int samples = 1;
    // The deferred pipeline's surfaces (g_buffer.h), which shaders that write one fill in place
    // of colour; null: none. One sample per pixel.
    GBuffer* g_buffer = nullptr;

    FrameBuffer(int width, int height, Color background, int sample_count = 1)
        : color(width, height),
          inverse_w(size_t(width) * size_t(height) * size_t(sample_count), 0.0f),
          samples(sample_count) {
        if (samples > 1) sample_color.resize(inverse_w.size());
        clear(background);
    }
    void clear(Color background) {
        std::fill(color.pixels.begin(), color.pixels.end(), background);
        std::fill(sample_color.begin(), sample_color.end(), background);
        std::fill(inverse_w.begin(), inverse_w.end(), 0.0f);
    }
    int width() const { return color.width; }
    int height() const { return color.height; }
    size_t pixel_count() const { return color.pixels.size(); }
    float* depth_plane(int sample) { return inverse_w.data() + size_t(sample) * pixel_count(); }
    const float* depth_plane(int sample) const {
        return inverse_w.data() + size_t(sample) * pixel_count();
    }
    // With one sample, the frame itself.
    Color* color_plane(int sample) {
        return samples == 1 ? color.pixels.data()
                            : sample_color.data() + size_t(sample) * pixel_count();
    }
    // Whether some sample of the pixel has nothing drawn.
    bool any_sample_empty(size_t pixel) const {
        for (int s = 0; s < samples; ++s)
            if (depth_plane(s)[pixel] == 0.0f) return true;
        return false;
    }
    // The pixel's colour from its samples (with several), summed pairwise: equal samples then
    // resolve to their own value, bit for bit.
    void resolve(size_t pixel) {
        if (samples == 1) return;
        Color sum[kMaxMsaaSamples];
        for (int s = 0; s < samples; ++s) sum[s] = sample_color[size_t(s) * pixel_count() + pixel];
        for (int n = samples; n > 1; n /= 2)
            for (int i = 0; i < n / 2; ++i) sum[i] = sum[2 * i] + sum[2 * i + 1];
        color.pixels[pixel] = sum[0] / float(samples);
    }
};

}  // namespace glint
