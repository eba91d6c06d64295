#include "shading/mip_texture.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

// Box-filters a level down: each texel of the smaller level averages the texels of the larger
// one whose centres fall into it (1, 2 or 3 per axis, so odd sizes lose nothing).
Texture downsample(const Texture& big) {
    Texture small;
    small.width = std::max(1, big.width / 2);
    small.height = std::max(1, big.height / 2);
    small.texels.resize(size_t(small.width) * size_t(small.height));
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) {
            int x0 = x * big.width / small.width,
                x1 = std::max(x0 + 1, (x + 1) * big.width / small.width);
            int y0 = y * big.height / small.height,
                y1 = std::max(y0 + 1, (y + 1) * big.height / small.height);
            Vec4 sum(0.0f);
            for (int j = y0; j < y1; ++j)
                for (int i = x0; i < x1; ++i) sum += big.texel(i, j);
            small.texels[size_t(y) * size_t(small.width) + size_t(x)] =
                sum / float((x1 - x0) * (y1 - y0));
        }
    return small;
}

}  // namespace

MipTexture::MipTexture(const Texture& base) {
    levels_.push_back(base);
    while (levels_.back().width > 1 || levels_.back().height > 1) {
        levels_.push_back(downsample(levels_.back()));
        levels_.back().sampler = base.sampler;  // every level wraps and filters alike
    }
    for (const Texture& level : levels_) views_.push_back(level.view());
}

float mip_lod(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
    const Vec2 size = Vec2(float(width), float(height));
    float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
    return rho > 0.0f ? std::log2(rho) : 0.0f;
}

}  // namespace glint
