#pragma once

#include <vector>

#include "core/math.h"
#include "scene/texture.h"

namespace glint {

// A texture with its mipmap pyramid: level 0 is the texture, each next level halves both sides
// (rounding down, at least 1) by averaging the texels it covers, down to 1 × 1.
struct MipTexture {
    std::vector<Texture> levels;

    explicit MipTexture(const Texture& base);

    // Trilinear filtering: bilinear lookups in the two levels around `lod` (log2 of texels per
    // pixel), blended linearly; lod ≤ 0 is plain bilinear on level 0. uv repeats.
    Vec4 sample(Vec2 uv, float lod) const;
};

// The level of detail for texture-space derivatives (texels moved per pixel step in x and y):
// log2 of the longer of the two footprints, as OpenGL specifies (ρ = max(|∂(u,v)/∂x|,
// |∂(u,v)/∂y|)).
float mip_lod(Vec2 duv_dx, Vec2 duv_dy, int width, int height);

}  // namespace glint
