#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/math.h"

namespace glint {

// A texture's texels as plain data, for code that also runs on a GPU.
struct TextureView {
    const Vec4* texels = nullptr;
    int width = 0;
    int height = 0;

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

    Vec4 texel(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
    TextureView view() const { return {texels.data(), width, height}; }
};

}  // namespace glint
