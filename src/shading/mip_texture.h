#pragma once

#include <cmath>
#include <vector>

#include "core/math.h"
#include "scene/texture.h"
#include "shading/classic_shading.h"

namespace glint {

// A mipmap pyramid as plain data, for code that also runs on a GPU.
struct MipTextureView {
    const TextureView* levels = nullptr;
    int count = 0;

    // Trilinear filtering: bilinear lookups in the two levels around `lod` (log2 of texels per
    // pixel), blended linearly; lod ≤ 0 is plain bilinear on level 0. uv repeats.
    GLINT_HD Vec4 sample(Vec2 uv, float lod) const {
        if (!(lod > 0.0f)) return sample_texture(levels[0], uv);
        float top = float(count - 1);
        lod = lod < top ? lod : top;
        int lower = int(std::floor(lod));
        float t = lod - float(lower);
        Vec4 a = sample_texture(levels[lower], uv);
        if (t == 0.0f || lower + 1 > int(top)) return a;
        return (1.0f - t) * a + t * sample_texture(levels[lower + 1], uv);
    }
};

// A texture with its mipmap pyramid: level 0 is the texture, each next level halves both sides
// (rounding down, at least 1) by averaging the texels it covers, down to 1 × 1.
class MipTexture {
  public:
    explicit MipTexture(const Texture& base);
    MipTexture(MipTexture&& other) noexcept = default;
    MipTexture(const MipTexture&) = delete;

    const std::vector<Texture>& levels() const { return levels_; }
    MipTextureView view() const { return {views_.data(), int(views_.size())}; }
    Vec4 sample(Vec2 uv, float lod) const { return view().sample(uv, lod); }

  private:
    std::vector<Texture> levels_;
    std::vector<TextureView> views_;  // of levels_
};

// The level of detail for texture-space derivatives (texels moved per pixel step in x and y):
// log2 of the longer of the two footprints, as OpenGL specifies (ρ = max(|∂(u,v)/∂x|,
// |∂(u,v)/∂y|)).
float mip_lod(Vec2 duv_dx, Vec2 duv_dy, int width, int height);

}  // namespace glint
