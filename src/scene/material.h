#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "core/math.h"
#include "scene/texture.h"

namespace glint {

// One texture a material reads: which (an index into Scene::textures, −1 for none), through
// which set of texture coordinates (0: TriangleMesh::uvs, 1: uvs1) and with which transform of
// them (KHR_texture_transform, applied to (u, v, 1)).
struct TextureRef {
    int32_t texture = -1;
    int32_t uv_set = 0;
    Mat3 uv_transform{1.0f};

    bool present() const { return texture >= 0; }
};

// What a material's textures are read with at one surface point: both sets of texture
// coordinates and the interpolated vertex colour (white where the mesh has none).
struct SurfaceCoordinates {
    Vec2 uv[2]{Vec2(0.0f), Vec2(0.0f)};
    Vec4 color{1.0f};
};

// glTF's alphaMode: opaque ignores alpha; mask shows the surface where alpha ≥ alpha_cutoff and
// nothing elsewhere; blend lets 1 − alpha of what is behind through.
enum class AlphaMode : uint8_t { kOpaque, kMask, kBlend };

// glTF's layers over the metallic-roughness base (KHR_materials_*), each off by default. The
// texture channels are the extensions': which one each reads is in its comment.

// KHR_materials_clearcoat: a clear dielectric layer of index 1.5 over the whole material, with
// its own roughness and normal.
struct ClearcoatLayer {
    float factor = 0.0f;
    TextureRef factor_map;  // R
    float roughness = 0.0f;
    TextureRef roughness_map;  // G
    TextureRef normal_map;
    float normal_scale = 1.0f;
};

// KHR_materials_sheen: back-scattering fibres (a Charlie microfacet lobe) over the base.
struct SheenLayer {
    Color color{0.0f};
    TextureRef color_map;  // RGB
    float roughness = 0.0f;
    TextureRef roughness_map;  // A
};

// KHR_materials_specular: the strength (factor) and tint (colour) of the dielectric base's
// reflection.
struct SpecularLayer {
    float factor = 1.0f;
    TextureRef factor_map;  // A
    Color color{1.0f};
    TextureRef color_map;  // RGB
};

// KHR_materials_volume: what light loses crossing the inside of a closed mesh. Zero thickness
// is a thin wall (no volume); the ray tracers measure the path inside, so only whether it is
// zero matters to them.
struct VolumeLayer {
    float thickness = 0.0f;
    Color attenuation_color{1.0f};
    float attenuation_distance = kInfinity;  // after which attenuation_color is what is left

    GLINT_HD bool present() const { return thickness > 0.0f && attenuation_distance < kInfinity; }
    // Beer–Lambert: what is left of light after `distance` inside, colour^(distance / d).
    GLINT_HD Color transmittance(float distance) const {
        if (!present()) return Color(1.0f);
        const float e = distance / attenuation_distance;
        return Color(std::pow(attenuation_color.x, e), std::pow(attenuation_color.y, e),
                     std::pow(attenuation_color.z, e));
    }
};

// One material carries both the classic fixed-function terms (OpenGL 2.1 / Direct3D 9: ambient,
// diffuse, specular, emission, shininess) used by the rasterizer and the Whitted tracer, and the
// physically based terms (metallic, roughness, transmission, IOR) used by the path tracers.
// Loaders fill `ambient` and `diffuse` from the base colour unless the file gives them.
struct Material {
    std::string name;

    Color base_color{0.8f};     // linear RGB albedo
    TextureRef base_color_map;  // multiplies base_color (and its alpha, alpha)
    float alpha = 1.0f;         // coverage, read by alpha_mode
    AlphaMode alpha_mode = AlphaMode::kOpaque;
    float alpha_cutoff = 0.5f;

    Color ambient{0.8f};  // classic ambient reflectance
    Color diffuse{0.8f};  // classic diffuse reflectance
    Color specular{0.0f};
    float shininess = 0.0f;  // Blinn-Phong exponent

    Color emission{0.0f};     // emitted radiance, W·sr⁻¹·m⁻²
    TextureRef emission_map;  // multiplies emission
    bool two_sided_emission = false;

    float reflectivity = 0.0f;    // weight of the perfect mirror term
    float transmission = 0.0f;    // weight of the refracted term
    TextureRef transmission_map;  // R: KHR_materials_transmission's texture, × transmission
    float ior = 1.5f;

    float metallic = 0.0f;
    float roughness = 1.0f;
    // glTF's metallicRoughnessTexture (linear): roughness × G, metallic × B.
    TextureRef metallic_roughness_map;
    // glTF's normalTexture: a tangent-space normal (OpenGL convention, +y up the texture's v
    // decreasing), its x and y scaled by normal_scale.
    TextureRef normal_map;
    float normal_scale = 1.0f;
    // glTF's occlusionTexture (R): how much of the ambient and environment light reaches the
    // point, 1 + occlusion_strength·(R − 1); read by the rasterizer, whose light is unshadowed.
    TextureRef occlusion_map;
    float occlusion_strength = 1.0f;
    // How the physically based integrators read the material (docs/scene-format.md): the
    // classic terms above (diffuse, specular and shininess, reflectivity, transmission), or
    // glTF's metallic-roughness model (base colour, metallic, roughness, transmission, ior).
    bool metallic_roughness = false;
    ClearcoatLayer clearcoat;
    SheenLayer sheen;
    SpecularLayer specular_layer;
    VolumeLayer volume;

    bool one_sided = false;  // back faces are invisible (culled) when set
    bool unlit = false;      // KHR_materials_unlit: shows base colour, ignores lights

    // Whether rays pass through its back faces: one-sided materials' are invisible, except
    // where the material refracts (the inside of a glass volume is what refracted rays meet).
    GLINT_HD bool ray_culls_back_faces() const { return one_sided && !(transmission > 0.0f); }

    // Sets base, ambient and diffuse together, as a file that gives only a colour means.
    void set_base_color(Color c) { base_color = ambient = diffuse = c; }
};

// One texture of a material at a surface point, or `fallback` without one (or where its
// transformed coordinates are not finite). `Textures` indexes to textures: the scene's vector, or
// an array of TextureView on a GPU.
// Whether any of the material's texture references is set (base colour, emission, transmission,
// metal/rough, normal, occlusion, the clearcoat, sheen and specular layers' maps).
inline bool has_textures(const Material& m) {
    for (const TextureRef* ref :
         {&m.base_color_map, &m.emission_map, &m.transmission_map, &m.metallic_roughness_map,
          &m.normal_map, &m.occlusion_map, &m.clearcoat.factor_map, &m.clearcoat.roughness_map,
          &m.clearcoat.normal_map, &m.sheen.color_map, &m.sheen.roughness_map,
          &m.specular_layer.factor_map, &m.specular_layer.color_map})
        if (ref->present()) return true;
    return false;
}

template <typename Textures>
GLINT_HD Vec4 material_texel(const TextureRef& ref, const Textures& textures,
                             const SurfaceCoordinates& at, Vec4 fallback) {
    if (ref.texture < 0) return fallback;
    Vec3 t = ref.uv_transform * Vec3(at.uv[ref.uv_set == 1 ? 1 : 0], 1.0f);
    if (!is_finite(t)) return fallback;
    return sample_texture(textures[size_t(ref.texture)], Vec2(t));
}

// The coverage a material's alpha mode makes of alpha = material alpha × texel alpha: 1 for
// opaque, 0 or 1 by the cutoff for mask, alpha itself (clamped to [0, 1]) for blend.
GLINT_HD inline float coverage(const Material& m, float texel_alpha) {
    const float a = m.alpha * texel_alpha;
    switch (m.alpha_mode) {
        case AlphaMode::kOpaque:
            return 1.0f;
        case AlphaMode::kMask:
            return a >= m.alpha_cutoff ? 1.0f : 0.0f;
        case AlphaMode::kBlend:
            return a < 0.0f ? 0.0f : (a > 1.0f ? 1.0f : a);
    }
    return 1.0f;
}

}  // namespace glint
