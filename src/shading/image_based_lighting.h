#pragma once

#include <array>
#include <vector>

#include "core/math.h"
#include "scene/texture.h"
#include "shading/environment_view.h"
#include "shading/mip_texture.h"

namespace glint {

// An environment map prepared for the rasterizer, which cannot trace rays to it (Karis 2013,
// "Real Shading in Unreal Engine 4"; Ramamoorthi and Hanrahan 2001):
// - diffuse light as irradiance E(n) = ∫ L(ω)·max(0, n·ω) dω from the map's projection onto the
//   first nine spherical harmonics, exact for a map that varies no faster than they do;
// - specular light by the split sum: radiance prefiltered with the GGX lobe at six roughnesses
//   (0, 0.2 … 1; 0 is the map itself), times the lobe's directional albedo F0·A + B from a table
//   over (n·v, roughness) integrated with the same GGX (height-correlated Smith) as `path`.
class ImageBasedLighting {
  public:
    explicit ImageBasedLighting(const EnvironmentView& environment);
    ImageBasedLighting(const ImageBasedLighting&) = delete;
    ImageBasedLighting& operator=(const ImageBasedLighting&) = delete;

    Color irradiance(Vec3 n) const;
    // Radiance along unit direction `r` averaged over the GGX lobe of `roughness` (α = r²).
    Color prefiltered_radiance(Vec3 r, float roughness) const;
    // (A, B) with ∫ f·cosθ dω = F0·A + B for a GGX lobe with Schlick's Fresnel from F0.
    Vec2 specular_albedo(float n_dot_v, float roughness) const;

    static constexpr int kRoughnessLevels = 6;

  private:
    Color environment_lookup(Vec3 d, float lod) const;

    EnvironmentView environment_;
    MipTexture map_;  // the environment's map with its pyramid, for prefiltering and roughness 0
    std::array<Color, 9> sh_{};
    std::vector<Texture> prefiltered_;  // roughness levels 1 … kRoughnessLevels − 1
    std::vector<Vec2> albedo_table_;
};

}  // namespace glint
