#pragma once

#include <algorithm>
#include <vector>

#include "film/image.h"

namespace glint {

// The rasterizer's render target: linear colour and a float depth buffer in [0, 1] (0 near).
struct FrameBuffer {
    Image color;
    std::vector<float> depth;

    FrameBuffer(int width, int height, Color background)
        : color(width, height), depth(size_t(width) * size_t(height), 1.0f) {
        clear(background);
    }
    void clear(Color background) {
        std::fill(color.pixels.begin(), color.pixels.end(), background);
        std::fill(depth.begin(), depth.end(), 1.0f);
    }
    int width() const { return color.width; }
    int height() const { return color.height; }
};

}  // namespace glint
