#pragma once

#include <algorithm>
#include <vector>

#include "film/image.h"

namespace glint {

// The rasterizer's render target: linear colour and, per pixel, 1/w of the nearest fragment so
// far (0: nothing drawn). 1/w is affine in screen space like a z buffer's depth, and a float of
// it keeps the same relative precision at every distance, where [0, 1] depth keeps almost none
// far from the near plane — the reversed-Z buffer with its far plane at infinity. Orthographic
// frames, where w is 1, hold their depth key instead (DepthKey: larger is nearer, 0 nothing).
struct FrameBuffer {
    Image color;
    std::vector<float> inverse_w;

    FrameBuffer(int width, int height, Color background)
        : color(width, height), inverse_w(size_t(width) * size_t(height), 0.0f) {
        clear(background);
    }
    void clear(Color background) {
        std::fill(color.pixels.begin(), color.pixels.end(), background);
        std::fill(inverse_w.begin(), inverse_w.end(), 0.0f);
    }
    int width() const { return color.width; }
    int height() const { return color.height; }
};

}  // namespace glint
