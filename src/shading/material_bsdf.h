#pragma once

#include <algorithm>
#include <cmath>

#include "scene/material.h"
#include "shading/bsdf.h"
#include "shading/classic_shading.h"
#include "shading/material_texels.h"
#include "shading/sheen.h"

namespace glint {

namespace material_bsdf_detail {

// How often to sample a lobe: its reflectance, but never so rarely that a dim lobe with a sharp
// peak is left to the others' samples.
GLINT_HD inline float selection_weight(float scale, Color reflectance) {
    return scale * std::max(0.05f, luminance(reflectance));
}

GLINT_HD inline void add_classic(Bsdf& bsdf, const Material& m, Color texel) {
    float r = std::clamp(m.reflectivity, 0.0f, 1.0f), t = std::clamp(m.transmission, 0.0f, 1.0f);
    if (r + t > 1.0f) {
        r /= r + t;
        t = 1.0f - r;
    }
    const float d = 1.0f - r - t;
    Color diffuse = glm::clamp(m.diffuse * texel, 0.0f, 1.0f);
    Color specular = m.shininess > 0.0f ? glm::clamp(m.specular, 0.0f, 1.0f) : Color(0.0f);
    float total = max_component(diffuse + specular);
    if (total > 1.0f) {
        diffuse /= total;
        specular /= total;
    }
    if (max_component(diffuse) > 0.0f)
        bsdf.add(Lobe{LobeType::kLambert, diffuse}, d, selection_weight(d, diffuse));
    if (max_component(specular) > 0.0f) {
        Lobe glossy{LobeType::kGgxReflection, specular};
        const float min_alpha = kMinAlpha;  // a local: std::max binds references, and device
                                            // code has no storage for a host constant
        glossy.alpha = std::max(min_alpha, std::sqrt(2.0f / (m.shininess + 2.0f)));
        bsdf.add(glossy, d, selection_weight(d, specular));
    }
    bsdf.add(Lobe{LobeType::kMirror, Color(1.0f)}, r, r);
    Lobe glass{LobeType::kSmoothDielectric, Color(1.0f)};
    glass.eta = m.ior;
    bsdf.add(glass, t, t);
}

GLINT_HD inline void add_metallic_roughness(Bsdf& bsdf, const Material& m,
                                            const SurfaceTexels& texels) {
    const Color base = glm::clamp(m.base_color * texels.base, 0.0f, 1.0f);
    const float min_alpha = kMinAlpha;  // a local, as in add_classic
    const float roughness = std::clamp(m.roughness * texels.roughness, 0.0f, 1.0f);
    const float alpha = std::max(min_alpha, roughness * roughness);
    const float metal = std::clamp(m.metallic * texels.metallic, 0.0f, 1.0f);
    const float transmission =
        (1.0f - metal) * std::clamp(m.transmission * texels.transmission, 0.0f, 1.0f);
    const float dielectric = 1.0f - metal - transmission;

    Lobe conductor{LobeType::kGgxReflection, base};
    conductor.alpha = alpha;
    conductor.fresnel = FresnelType::kSchlick;
    bsdf.add(conductor, metal, selection_weight(metal, base));

    Lobe glass{LobeType::kRoughDielectric, base};
    glass.alpha = alpha;
    glass.eta = m.ior;
    bsdf.add(glass, transmission, transmission);

    // KHR_materials_specular scales and tints the dielectric's reflection; what it no longer
    // reflects reaches the diffuse base.
    const float specular = std::clamp(m.specular_layer.factor * texels.specular, 0.0f, 1.0f);
    const Color tint = glm::clamp(m.specular_layer.color * texels.specular_color, 0.0f, 1.0f);
    Lobe coat{LobeType::kGgxReflection, specular * tint};
    coat.alpha = alpha;
    coat.eta = m.ior;
    coat.fresnel = FresnelType::kDielectric;
    bsdf.add(coat, dielectric, 0.25f * dielectric * specular * max_component(tint));
    Lobe under{LobeType::kLambert, base};
    under.coat_eta = m.ior;
    under.coat_weight = specular * max_component(tint);
    bsdf.add(under, dielectric, selection_weight(dielectric, base));

    const SheenLayer& sheen = m.sheen;
    const Color sheen_color = glm::clamp(sheen.color * texels.sheen_color, 0.0f, 1.0f);
    if (max_component(sheen_color) > 0.0f) {
        const float min_roughness = kMinSheenRoughness;  // a local, as min_alpha
        const float sheen_roughness =
            std::clamp(sheen.roughness * texels.sheen_roughness, min_roughness, 1.0f);
        Lobe fibres{LobeType::kSheen, sheen_color};
        fibres.alpha = sheen_roughness * sheen_roughness;
        bsdf.add(fibres, 1.0f, selection_weight(0.5f, sheen_color), BsdfLayer::kSheen);
        bsdf.sheen = max_component(sheen_color);
        bsdf.sheen_roughness = sheen_roughness;
    }

    const ClearcoatLayer& clearcoat = m.clearcoat;
    const float coat_strength = std::clamp(clearcoat.factor * texels.clearcoat, 0.0f, 1.0f);
    if (coat_strength > 0.0f) {
        const float coat_roughness =
            std::clamp(clearcoat.roughness * texels.clearcoat_roughness, 0.0f, 1.0f);
        Lobe clear{LobeType::kGgxReflection, Color(1.0f)};
        clear.alpha = std::max(min_alpha, coat_roughness * coat_roughness);
        clear.eta = 1.5f;
        clear.fresnel = FresnelType::kDielectric;
        bsdf.add(clear, coat_strength, 0.25f * coat_strength, BsdfLayer::kCoat);
        bsdf.coat = coat_strength;
        bsdf.coat_eta = clear.eta;
    }
}

}  // namespace material_bsdf_detail

// The physically based reading of a material at a surface point (docs/scene-format.md, "How
// `path` and `light` shade"), with `texels` what the material's textures say there and
// `normal` the unit shading normal on the front side.
//
// Classic materials: the share not given to reflectivity r and transmission t, d = 1 − r − t,
// is Lambertian with reflectance d·diffuse plus a GGX lobe of constant colour d·specular and
// width α = √(2 / (shininess + 2)) (Walter et al.'s Blinn-Phong match); r is a perfect mirror,
// t smooth glass of index ior. Where diffuse + specular exceeds 1 both are scaled down, so the
// material never creates energy.
//
// Metallic-roughness materials (glTF): α = roughness²; a share `metallic` is a GGX conductor
// with Schlick's Fresnel from F0 = base colour; of the rest, a share `transmission` is rough
// glass of index ior tinted by the base colour, and the remainder a Lambertian base under a
// GGX dielectric coat of index ior (the base weighted by (1 − F(θo))(1 − F(θi)): reciprocal and
// energy-conserving). glTF's layers (docs/scene-format.md, "glTF materials"): specular scales
// and tints the coat's Fresnel (and by as much less dims the diffuse base); sheen adds a Charlie
// lobe that dims the base by its albedo; a clear coat adds a GGX dielectric of index 1.5 about
// the coat's normal that dims everything beneath by its Fresnel reflectance.
GLINT_HD inline Bsdf make_bsdf(const Material& material, const SurfaceTexels& texels,
                               const SurfaceNormals& normals) {
    Bsdf bsdf;
    bsdf.frame = Frame::from_z(normals.shading);
    bsdf.coat_frame = Frame::from_z(normals.coat);
    if (material.metallic_roughness)
        material_bsdf_detail::add_metallic_roughness(bsdf, material, texels);
    else
        material_bsdf_detail::add_classic(bsdf, material, texels.base);
    return bsdf;
}

}  // namespace glint
