#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"

namespace glint {

// How texture coordinates outside [0, 1) map back onto the texels (glTF's sampler wrapS/T).
enum class TextureWrap : uint8_t { kRepeat, kClampToEdge, kMirroredRepeat };

// How a texture is read (glTF's sampler): the wrap per axis; nearest-texel or bilinear lookups
// (magFilter); and whether minification reads the mipmap pyramid (a *_MIPMAP_* minFilter) or
// level 0 alone.
struct TextureSampler {
    TextureWrap wrap_u = TextureWrap::kRepeat;
    TextureWrap wrap_v = TextureWrap::kRepeat;
    bool nearest = false;
    bool mipmaps = true;
};

// A texture's texels as plain data, for code that also runs on a GPU.
struct TextureView {
    const Vec4* texels = nullptr;
    int width = 0;
    int height = 0;
    TextureSampler sampler;

    GLINT_HD Vec4 texel(int x, int y) const {
        return texels[size_t(y) * size_t(width) + size_t(x)];
    }
};

// A decoded image, row 0 at the top, texels in linear RGBA (colour textures are decoded from
// sRGB at load time so filtering happens in linear space).
struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<Vec4> texels;
    TextureSampler sampler;

    Vec4 texel(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
    TextureView view() const { return {texels.data(), width, height, sampler}; }
};

// Texel index i of a row or column of n texels under a wrap mode.
GLINT_HD inline int wrap_texel(int i, int n, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::kClampToEdge:
            return i < 0 ? 0 : (i >= n ? n - 1 : i);
        case TextureWrap::kMirroredRepeat: {
            int m = ((i % (2 * n)) + 2 * n) % (2 * n);
            return m < n ? m : 2 * n - 1 - m;
        }
        case TextureWrap::kRepeat:
            break;
    }
    return ((i % n) + n) % n;
}

// One lookup in level 0 by the texture's sampler; uv in glTF's convention (v = 0 at the top
// row). `Tex` is a Texture or a TextureView (anything with width, height, sampler and
// texel(x, y)).
template <typename Tex>
GLINT_HD Vec4 sample_texture(const Tex& t, Vec2 uv) {
    const TextureSampler& s = t.sampler;
    // Far outside [0, 1) float texel positions lose their fraction and int conversion overflows;
    // repeat and mirror are periodic, so reduce first.
    auto reduce = [](float c, TextureWrap wrap) {
        return wrap == TextureWrap::kClampToEdge ? std::fmin(std::fmax(c, -1.0f), 2.0f)
                                                 : c - 2.0f * std::floor(0.5f * c);
    };
    uv = Vec2(reduce(uv.x, s.wrap_u), reduce(uv.y, s.wrap_v));
    if (s.nearest) {
        int x = wrap_texel(int(std::floor(uv.x * float(t.width))), t.width, s.wrap_u);
        int y = wrap_texel(int(std::floor(uv.y * float(t.height))), t.height, s.wrap_v);
        return t.texel(x, y);
    }
    float x = uv.x * float(t.width) - 0.5f, y = uv.y * float(t.height) - 0.5f;
    float fx = std::floor(x), fy = std::floor(y);
    float ax = x - fx, ay = y - fy;
    int x0 = wrap_texel(int(fx), t.width, s.wrap_u),
        x1 = wrap_texel(int(fx) + 1, t.width, s.wrap_u);
    int y0 = wrap_texel(int(fy), t.height, s.wrap_v),
        y1 = wrap_texel(int(fy) + 1, t.height, s.wrap_v);
    return (1 - ay) * ((1 - ax) * t.texel(x0, y0) + ax * t.texel(x1, y0)) +
           ay * ((1 - ax) * t.texel(x0, y1) + ax * t.texel(x1, y1));
}

}  // namespace glint
