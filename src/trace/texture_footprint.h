#pragma once

#include <memory>
#include <vector>

#include "accel/hit.h"
#include "scene/scene.h"
#include "shading/material_texels.h"
#include "shading/mip_texture.h"

namespace glint {

// Texture filtering in the ray tracers by ray cones (Akenine-Möller et al., "Texture Level of
// Detail Strategies for Real-Time Ray Tracing", 2019): a camera ray carries a cone as wide as its
// pixel (narrower with more samples per pixel: RenderContext::camera_cone), growing by `spread`
// per unit distance through mirrors and glass (their curvature is
// ignored); where it meets a textured triangle, the mip level is
//   λ = ½·log2(texel area / world area of the triangle) + log2(width) − log2|n·d|,
// which at 1 spp reads what the pixel covers instead of aliasing level 0. After a rough bounce
// the cone is dropped (width 0: level 0, bilinear): noise dominates there.
struct RayCone {
    float width = 0.0f;   // at the ray's origin
    float spread = 0.0f;  // radians per unit distance (0 and no width: no cone)

    RayCone at(float distance) const { return {width + spread * distance, spread}; }
    bool present() const { return spread > 0.0f || width > 0.0f; }
};

// The mipmap pyramids of a scene's material textures, for the ray tracers (none for the
// environment map, which is read where rays leave the scene, or for textures without mipmaps).
class SceneMipmaps {
  public:
    explicit SceneMipmaps(const Scene& scene);
    const MipTexture* operator[](size_t texture) const { return mips_[texture].get(); }

  private:
    std::vector<std::unique_ptr<MipTexture>> mips_;
};

// The material's texels at a hit seen through `cone` (already grown to the hit) along unit
// direction d: mip levels from the triangle's texel density where the hit is on a mesh and the
// texture has mipmaps, level 0 otherwise (analytic shapes, no cone).
SurfaceTexels cone_texels(const Scene& scene, const SceneMipmaps& mips, const Material& m,
                          const Hit& hit, Vec3 d, const RayCone& cone);

}  // namespace glint
