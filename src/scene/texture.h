#pragma once

#include <string>
#include <vector>

#include "core/math.h"

namespace glint {

// A decoded image, row 0 at the top, texels in linear RGBA (colour textures are decoded from
// sRGB at load time so filtering happens in linear space).
struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<Vec4> texels;

    Vec4 texel(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
};

}  // namespace glint
