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

// Pixels [x0, x1) × [y0, y1) of an image; all zero means the whole image.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    bool whole() const { return x0 == 0 && y0 == 0 && x1 == 0 && y1 == 0; }
    bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool operator==(const PixelRect&) const = default;
};

// `rect`, or the whole width × height image when it is whole().
inline PixelRect region_of(const PixelRect& rect, int width, int height) {
    return rect.whole() ? PixelRect{0, 0, width, height} : rect;
}

// The pixels of `rect` (inside the image) as an image of their own.
inline Image crop_image(const Image& image, const PixelRect& rect) {
    if (rect == PixelRect{0, 0, image.width, image.height}) return image;
    Image out(rect.width(), rect.height(), image.content);
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) out.at(x - rect.x0, y - rect.y0) = image.at(x, y);
    return out;
}

}  // namespace glint
