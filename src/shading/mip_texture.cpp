#include "shading/mip_texture.h"

#include <algorithm>
#include <cmath>

#include "shading/classic_shading.h"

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
    levels.push_back(base);
    while (levels.back().width > 1 || levels.back().height > 1)
        levels.push_back(downsample(levels.back()));
}

Vec4 MipTexture::sample(Vec2 uv, float lod) const {
    if (!(lod > 0.0f)) return sample_texture(levels[0], uv);
    float top = float(levels.size() - 1);
    lod = std::min(lod, top);
    int lower = int(std::floor(lod));
    float t = lod - float(lower);
    Vec4 a = sample_texture(levels[size_t(lower)], uv);
    if (t == 0.0f || lower + 1 > int(top)) return a;
    return (1.0f - t) * a + t * sample_texture(levels[size_t(lower) + 1], uv);
}

float mip_lod(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
    const Vec2 size = Vec2(float(width), float(height));
    float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
    return rho > 0.0f ? std::log2(rho) : 0.0f;
}

}  // namespace glint
