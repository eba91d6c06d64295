#include "shading/material_bsdf.h"

#include <algorithm>

namespace glint {

namespace {

// How often to sample a lobe: its reflectance, but never so rarely that a dim lobe with a sharp
// peak is left to the others' samples.
float selection_weight(float scale, Color reflectance) {
    return scale * std::max(0.05f, luminance(reflectance));
}

void add_classic(Bsdf& bsdf, const Material& m, Color texel) {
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
        glossy.alpha = std::max(kMinAlpha, std::sqrt(2.0f / (m.shininess + 2.0f)));
        bsdf.add(glossy, d, selection_weight(d, specular));
    }
    bsdf.add(Lobe{LobeType::kMirror, Color(1.0f)}, r, r);
    Lobe glass{LobeType::kSmoothDielectric, Color(1.0f)};
    glass.eta = m.ior;
    bsdf.add(glass, t, t);
}

void add_metallic_roughness(Bsdf& bsdf, const Material& m, Color texel) {
    const Color base = glm::clamp(m.base_color * texel, 0.0f, 1.0f);
    const float alpha = std::max(kMinAlpha, m.roughness * m.roughness);
    const float metal = std::clamp(m.metallic, 0.0f, 1.0f);
    const float transmission = (1.0f - metal) * std::clamp(m.transmission, 0.0f, 1.0f);
    const float dielectric = 1.0f - metal - transmission;

    Lobe conductor{LobeType::kGgxReflection, base};
    conductor.alpha = alpha;
    conductor.fresnel = FresnelType::kSchlick;
    bsdf.add(conductor, metal, selection_weight(metal, base));

    Lobe glass{LobeType::kRoughDielectric, base};
    glass.alpha = alpha;
    glass.eta = m.ior;
    bsdf.add(glass, transmission, transmission);

    Lobe coat{LobeType::kGgxReflection, Color(1.0f)};
    coat.alpha = alpha;
    coat.eta = m.ior;
    coat.fresnel = FresnelType::kDielectric;
    bsdf.add(coat, dielectric, 0.25f * dielectric);
    Lobe under{LobeType::kLambert, base};
    under.coat_eta = m.ior;
    bsdf.add(under, dielectric, selection_weight(dielectric, base));
}

}  // namespace

Bsdf make_bsdf(const Material& material, Color texel, Vec3 normal) {
    Bsdf bsdf;
    bsdf.frame = Frame::from_z(normal);
    if (material.metallic_roughness)
        add_metallic_roughness(bsdf, material, texel);
    else
        add_classic(bsdf, material, texel);
    return bsdf;
}

}  // namespace glint
