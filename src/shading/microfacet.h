#pragma once

#include "core/math.h"

namespace glint {

// The isotropic GGX (Trowbridge–Reitz) microfacet distribution in a local frame with the
// macro-surface normal +z, with Smith's height-correlated masking-shadowing and Heitz's (2018)
// sampling of the normals visible from a direction. α is the width (glTF: roughness²).
struct Ggx {
    float alpha;

    // D(m): the density of micro-normals, normalised so that ∫ D(m)·cosθm dm = 1.
    GLINT_HD float d(Vec3 m) const {
        float cos2 = m.z * m.z;
        if (cos2 <= 0.0f) return 0.0f;
        float a2 = alpha * alpha;
        float denominator = cos2 * (a2 - 1.0f) + 1.0f;
        return a2 / (kPi * denominator * denominator);
    }
    // Smith's Λ(w), from which G1 = 1 / (1 + Λ) and the height-correlated G = 1 / (1 + Λo + Λi).
    GLINT_HD float lambda(Vec3 w) const {
        float cos2 = w.z * w.z;
        if (cos2 <= 0.0f) return kInfinity;
        float tan2 = std::max(0.0f, 1.0f - cos2) / cos2;
        return 0.5f * (std::sqrt(1.0f + alpha * alpha * tan2) - 1.0f);
    }
    GLINT_HD float g1(Vec3 w) const { return 1.0f / (1.0f + lambda(w)); }
    GLINT_HD float g(Vec3 wo, Vec3 wi) const { return 1.0f / (1.0f + lambda(wo) + lambda(wi)); }

    // The density of the micro-normals visible from wo (wo.z > 0): G1(wo)·max(0, wo·m)·D(m)/wo.z.
    GLINT_HD float visible_pdf(Vec3 wo, Vec3 m) const {
        float wo_m = glm::dot(wo, m);
        if (wo_m <= 0.0f || wo.z <= 0.0f) return 0.0f;
        return g1(wo) * wo_m * d(m) / wo.z;
    }

    // A micro-normal visible from wo (wo.z > 0), distributed by visible_pdf.
    GLINT_HD Vec3 sample_visible(Vec3 wo, Vec2 u) const {
        // Stretch to the hemisphere configuration, sample the projected disk, unstretch.
        Vec3 vh = glm::normalize(Vec3(alpha * wo.x, alpha * wo.y, wo.z));
        float len2 = vh.x * vh.x + vh.y * vh.y;
        Vec3 t1 = len2 > 0.0f ? Vec3(-vh.y, vh.x, 0.0f) / std::sqrt(len2) : Vec3(1, 0, 0);
        Vec3 t2 = glm::cross(vh, t1);
        float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
        float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
        float s = 0.5f * (1.0f + vh.z);
        p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
        Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
        return glm::normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)));
    }
};

// The narrowest GGX lobe the physically based materials use: narrower ones (a roughness of 0)
// would have a peak beyond float range; this one is a mirror to the eye.
inline constexpr float kMinAlpha = 2e-3f;

}  // namespace glint
