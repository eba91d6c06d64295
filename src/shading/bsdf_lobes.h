#pragma once

#include "core/math.h"
#include "shading/fresnel.h"
#include "shading/microfacet.h"
#include "shading/sampling.h"
#include "shading/sheen.h"

namespace glint {

// The scattering lobes the physically based integrators use, each with eval, sample and pdf,
// in a local frame whose +z is the shading normal on the surface's front (outer) side. wo and wi
// both point away from the surface; wo towards the viewer (or the previous vertex), wi towards
// the light. Values are BSDF values f(wo, wi), without the cosine.

// Which quantity a path carries: radiance from the camera, or importance from the lights. Only
// refraction differs between them (radiance is compressed by η² entering a denser medium).
enum class TransportMode { kRadiance, kImportance };

enum class LobeType {
    kLambert,           // ρ/π; optionally under a dielectric coat (see coat_eta)
    kMirror,            // perfect specular reflection of colour `color` (delta)
    kSmoothDielectric,  // Fresnel reflection and refraction, interface of index `eta` (delta)
    kGgxReflection,     // rough reflection with Fresnel `fresnel`
    kRoughDielectric,   // GGX reflection and refraction, interface of index `eta`
    kSheen,             // Charlie fibres (Estevez & Kulla 2017), Neubelt & Pettineo's visibility
};

enum class FresnelType {
    kConstant,    // `color` at every angle (the classic specular colour)
    kSchlick,     // Schlick's approximation from F0 = `color` (metals)
    kDielectric,  // exact, for an interface of index `eta` (a clear coat over a base)
};

struct Lobe {
    LobeType type = LobeType::kLambert;
    Color color{0.0f};   // reflectance, F0 or transmission tint, already scaled by its weight
    float alpha = 0.0f;  // GGX width
    float eta = 1.5f;    // inside over outside index of refraction
    FresnelType fresnel = FresnelType::kConstant;
    float coat_eta = 0.0f;  // Lambert under a coat: weighted by (1 − w·F(cos_o))(1 − w·F(cos_i))
    float coat_weight = 1.0f;  // w: the coat's strength (KHR_materials_specular)
};

struct LobeSample {
    Vec3 wi{0.0f};
    Color f{0.0f};
    float pdf = 0.0f;
    bool delta = false;
};

namespace lobe_detail {

GLINT_HD inline float abs_cos(Vec3 w) { return std::fabs(w.z); }

// The Fresnel reflectance of an interface of relative index `eta` (inside over outside) for a
// direction whose cosine with the interface normal (pointing outside) is `cos_o`; negative
// cosines arrive from inside.
GLINT_HD inline float dielectric_fresnel(float cos_o, float eta) {
    return cos_o >= 0.0f ? fresnel_dielectric(cos_o, 1.0f / eta) : fresnel_dielectric(-cos_o, eta);
}

GLINT_HD inline Color fresnel(const Lobe& lobe, float cos_h) {
    switch (lobe.fresnel) {
        case FresnelType::kSchlick: {
            float m = 1.0f - glm::clamp(cos_h, 0.0f, 1.0f);
            float m5 = m * m * m * m * m;
            return lobe.color + (Color(1.0f) - lobe.color) * m5;
        }
        case FresnelType::kDielectric:
            return lobe.color * dielectric_fresnel(cos_h, lobe.eta);
        case FresnelType::kConstant:
            break;
    }
    return lobe.color;
}

// Reflection-only lobes are two-sided: they reflect on the side wo is on.
GLINT_HD inline bool to_upper_side(Vec3& wo, Vec3& wi) {
    if (wo.z < 0.0f) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    return wo.z > 0.0f && wi.z > 0.0f;
}

// The generalised half vector of a rough dielectric, facing +z, and η' (1 for reflection).
GLINT_HD inline bool dielectric_half_vector(Vec3 wo, Vec3 wi, float eta, Vec3& wm, float& etap) {
    float cos_o = wo.z, cos_i = wi.z;
    if (cos_o == 0.0f || cos_i == 0.0f) return false;
    bool reflect = cos_o * cos_i > 0.0f;
    etap = reflect ? 1.0f : (cos_o > 0.0f ? eta : 1.0f / eta);
    wm = wi * etap + wo;
    float len2 = glm::dot(wm, wm);
    if (!(len2 > 0.0f)) return false;
    wm /= std::sqrt(len2);
    if (wm.z < 0.0f) wm = -wm;
    // Micro-facets seen from behind by either direction do not scatter.
    return glm::dot(wm, wi) * cos_i >= 0.0f && glm::dot(wm, wo) * cos_o >= 0.0f;
}

GLINT_HD inline Color rough_dielectric_eval(const Lobe& lobe, Vec3 wo, Vec3 wi,
                                            TransportMode mode) {
    Vec3 wm;
    float etap;
    if (!dielectric_half_vector(wo, wi, lobe.eta, wm, etap)) return Color(0.0f);
    Ggx ggx{lobe.alpha};
    float f = dielectric_fresnel(glm::dot(wo, wm), lobe.eta);
    float cos_o = wo.z, cos_i = wi.z;
    if (etap == 1.0f) return Color(ggx.d(wm) * ggx.g(wo, wi) * f / std::fabs(4.0f * cos_i * cos_o));
    float denominator = glm::dot(wi, wm) + glm::dot(wo, wm) / etap;
    denominator *= denominator;
    float value = ggx.d(wm) * (1.0f - f) * ggx.g(wo, wi) *
                  std::fabs(glm::dot(wi, wm) * glm::dot(wo, wm) / (cos_i * cos_o * denominator));
    if (mode == TransportMode::kRadiance) value /= etap * etap;
    return lobe.color * value;
}

GLINT_HD inline float rough_dielectric_pdf(const Lobe& lobe, Vec3 wo, Vec3 wi) {
    Vec3 wm;
    float etap;
    if (!dielectric_half_vector(wo, wi, lobe.eta, wm, etap)) return 0.0f;
    Ggx ggx{lobe.alpha};
    float r = dielectric_fresnel(glm::dot(wo, wm), lobe.eta), t = 1.0f - r;
    // Normals visible from wo, or from −wo for wo inside (where lobe_sample draws them).
    float pdf_m = ggx.visible_pdf(wo.z < 0.0f ? -wo : wo, wm);
    if (etap == 1.0f) return pdf_m / (4.0f * std::fabs(glm::dot(wo, wm))) * r;
    float denominator = glm::dot(wi, wm) + glm::dot(wo, wm) / etap;
    return pdf_m * std::fabs(glm::dot(wi, wm)) / (denominator * denominator) * t;
}

}  // namespace lobe_detail

// f(wo, wi) of a non-delta lobe (zero for delta lobes: they scatter into single directions).
GLINT_HD inline Color lobe_eval(const Lobe& lobe, Vec3 wo, Vec3 wi, TransportMode mode) {
    using namespace lobe_detail;
    switch (lobe.type) {
        case LobeType::kLambert: {
            if (!to_upper_side(wo, wi)) return Color(0.0f);
            Color f = lobe.color / kPi;
            if (lobe.coat_eta > 0.0f)
                f *= (1.0f - lobe.coat_weight * dielectric_fresnel(wo.z, lobe.coat_eta)) *
                     (1.0f - lobe.coat_weight * dielectric_fresnel(wi.z, lobe.coat_eta));
            return f;
        }
        case LobeType::kSheen:
            return to_upper_side(wo, wi) ? lobe.color * sheen_value(lobe.alpha, wo, wi)
                                         : Color(0.0f);
        case LobeType::kGgxReflection: {
            if (!to_upper_side(wo, wi)) return Color(0.0f);
            Vec3 wm = glm::normalize(wo + wi);
            Ggx ggx{lobe.alpha};
            return fresnel(lobe, glm::dot(wo, wm)) *
                   (ggx.d(wm) * ggx.g(wo, wi) / (4.0f * wo.z * wi.z));
        }
        case LobeType::kRoughDielectric:
            return rough_dielectric_eval(lobe, wo, wi, mode);
        case LobeType::kMirror:
        case LobeType::kSmoothDielectric:
            break;
    }
    return Color(0.0f);
}

// The density (solid angle) with which lobe_sample picks wi; zero for delta lobes.
GLINT_HD inline float lobe_pdf(const Lobe& lobe, Vec3 wo, Vec3 wi) {
    using namespace lobe_detail;
    switch (lobe.type) {
        case LobeType::kLambert:
        case LobeType::kSheen:
            return to_upper_side(wo, wi) ? wi.z / kPi : 0.0f;
        case LobeType::kGgxReflection: {
            if (!to_upper_side(wo, wi)) return 0.0f;
            Vec3 wm = glm::normalize(wo + wi);
            return Ggx{lobe.alpha}.visible_pdf(wo, wm) / (4.0f * glm::dot(wo, wm));
        }
        case LobeType::kRoughDielectric:
            return rough_dielectric_pdf(lobe, wo, wi);
        case LobeType::kMirror:
        case LobeType::kSmoothDielectric:
            break;
    }
    return 0.0f;
}

GLINT_HD inline bool lobe_is_delta(const Lobe& lobe) {
    return lobe.type == LobeType::kMirror || lobe.type == LobeType::kSmoothDielectric;
}

// Picks wi for wo from uniform numbers uc and u; false when the lobe scatters nothing there.
GLINT_HD inline bool lobe_sample(const Lobe& lobe, Vec3 wo, float uc, Vec2 u, TransportMode mode,
                                 LobeSample& out) {
    using namespace lobe_detail;
    if (wo.z == 0.0f) return false;
    const float side = wo.z > 0.0f ? 1.0f : -1.0f;
    switch (lobe.type) {
        case LobeType::kLambert:
        case LobeType::kSheen: {  // broad enough for cosine sampling
            Vec3 wi = sample_cosine_hemisphere(u);
            wi.z *= side;
            out = {wi, lobe_eval(lobe, wo, wi, mode), abs_cos(wi) / kPi, false};
            return out.pdf > 0.0f;
        }
        case LobeType::kMirror: {
            Vec3 wi(-wo.x, -wo.y, wo.z);
            out = {wi, lobe.color / abs_cos(wi), 1.0f, true};
            return true;
        }
        case LobeType::kSmoothDielectric: {
            float r = dielectric_fresnel(wo.z, lobe.eta);
            if (uc < r) {
                Vec3 wi(-wo.x, -wo.y, wo.z);
                out = {wi, Color(r / abs_cos(wi)), r, true};
                return true;
            }
            float etap = wo.z > 0.0f ? lobe.eta : 1.0f / lobe.eta;
            Vec3 wi;
            if (!refract_direction(-wo, Vec3(0, 0, side), 1.0f / etap, wi)) return false;
            Color f = lobe.color * ((1.0f - r) / abs_cos(wi));
            if (mode == TransportMode::kRadiance) f /= etap * etap;
            out = {wi, f, 1.0f - r, true};
            return wi.z * wo.z < 0.0f;
        }
        case LobeType::kGgxReflection: {
            Vec3 wo_up(wo.x, wo.y, std::fabs(wo.z));
            Vec3 wm = Ggx{lobe.alpha}.sample_visible(wo_up, u);
            Vec3 wi = reflect_direction(-wo_up, wm);
            if (wi.z <= 0.0f) return false;
            wi.z *= side;
            out = {wi, lobe_eval(lobe, wo, wi, mode), lobe_pdf(lobe, wo, wi), false};
            return out.pdf > 0.0f;
        }
        case LobeType::kRoughDielectric: {
            Vec3 wo_up = wo * side;
            Vec3 wm = Ggx{lobe.alpha}.sample_visible(wo_up, u);  // facing wo_up, +z side
            float cos_h = glm::dot(wo, wm);                      // same sign as wo.z
            float r = dielectric_fresnel(cos_h, lobe.eta);
            Vec3 wi;
            if (uc < r) {
                wi = reflect_direction(-wo, wm);
                if (wi.z * wo.z <= 0.0f) return false;
            } else {
                float etap = cos_h > 0.0f ? lobe.eta : 1.0f / lobe.eta;
                Vec3 n = cos_h > 0.0f ? wm : -wm;
                if (!refract_direction(-wo, n, 1.0f / etap, wi)) return false;
                if (wi.z * wo.z >= 0.0f) return false;
            }
            out = {wi, lobe_eval(lobe, wo, wi, mode), lobe_pdf(lobe, wo, wi), false};
            return out.pdf > 0.0f;
        }
    }
    return false;
}

}  // namespace glint
