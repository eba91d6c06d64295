#include "io/bump_map.h"

#include <glm/geometric.hpp>

namespace glint {

namespace {

float height_of(Vec4 texel, char channel) {
    switch (channel) {
        case 'r':
            return texel.x;
        case 'g':
            return texel.y;
        case 'b':
            return texel.z;
        case 'm':
            return texel.w;
        default:
            return 0.2126f * texel.x + 0.7152f * texel.y + 0.0722f * texel.z;
    }
}

}  // namespace

Texture normal_map_from_heights(const Texture& heights, char channel, float strength) {
    Texture out = heights;
    const int w = heights.width, h = heights.height;
    const TextureSampler& s = heights.sampler;
    auto at = [&](int x, int y) {
        return height_of(heights.texel(wrap_texel(x, w, s.wrap_u), wrap_texel(y, h, s.wrap_v)),
                         channel);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Row 0 is the top: up the image is towards y − 1.
            const float across = 0.5f * (at(x + 1, y) - at(x - 1, y));
            const float up = 0.5f * (at(x, y - 1) - at(x, y + 1));
            const Vec3 n = glm::normalize(Vec3(-strength * across, -strength * up, 1.0f));
            out.texels[size_t(y) * size_t(w) + size_t(x)] = Vec4(0.5f * (n + Vec3(1.0f)), 1.0f);
        }
    return out;
}

}  // namespace glint
