#pragma once

#include <vector>

#include "core/math.h"

namespace glint {

// What an image's values mean, so that PNG output shows each kind sensibly: radiance is exposed,
// tone mapped and sRGB-encoded; normals in [−1, 1] are shown as (n + 1)/2; depth in scene units
// is scaled by the image's largest depth. Linear outputs (EXR, PFM) always store the raw values.
enum class ImageContent { kRadiance, kNormal, kDepth };

// A linear RGB float image, row 0 at the top.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<Color> pixels;
    ImageContent content = ImageContent::kRadiance;

    Image() = default;
    Image(int w, int h, ImageContent c = ImageContent::kRadiance)
        : width(w), height(h), pixels(size_t(w) * size_t(h), Color(0.0f)), content(c) {}

    Color& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    const Color& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

}  // namespace glint
