#pragma once

#include "shading/bsdf_lobes.h"

namespace glint {

struct BsdfSample {
    Vec3 wi{0.0f};  // world space, unit
    Color f{0.0f};  // the BSDF value along wi (the sum of every non-delta lobe, or the delta one)
    float pdf = 0.0f;
    bool delta = false;
};

// Where a lobe sits in glTF's layering: the base (metal, glass, dielectric over diffuse), sheen
// on it, a clear coat over both. Each layer dims those beneath by what it reflects.
enum class BsdfLayer : uint8_t { kBase, kSheen, kCoat };

// A material's scattering at one surface point: a weighted set of lobes in the shading frame
// (coat lobes in the coat's own frame). Sampling picks a lobe in proportion to its selection
// weight (an estimate of its albedo) and reports the density of the whole mixture, so that MIS
// sees one BSDF.
struct Bsdf {
    static constexpr int kMaxLobes = 6;
    Frame frame;  // z: the shading normal on the front side
    Lobe lobes[kMaxLobes];
    float scales[kMaxLobes] = {};   // each lobe's share of the material: its values are scaled
    float weights[kMaxLobes] = {};  // how often sampling picks it
    BsdfLayer layers[kMaxLobes] = {};
    int count = 0;

    // The coat: its normal's frame, strength and index; it dims the lobes beneath by
    // (1 − coat·F(cos θo))(1 − coat·F(cos θi)), cosines about its normal (reciprocal).
    Frame coat_frame;
    float coat = 0.0f;
    float coat_eta = 1.5f;
    // The sheen: max(sheen colour) and roughness; it dims the base by
    // min(1 − s·E(cos θo), 1 − s·E(cos θi)) (glTF's albedo scaling, E from sheen_albedo).
    float sheen = 0.0f;
    float sheen_roughness = 1.0f;

    GLINT_HD void add(const Lobe& lobe, float scale, float weight,
                      BsdfLayer layer = BsdfLayer::kBase) {
        if (!(scale > 0.0f) || !(weight > 0.0f) || count == kMaxLobes) return;
        lobes[count] = lobe;
        scales[count] = scale;
        layers[count] = layer;
        weights[count++] = weight;
    }
    GLINT_HD bool empty() const { return count == 0; }
    GLINT_HD bool has_non_delta() const {
        for (int i = 0; i < count; ++i)
            if (!lobe_is_delta(lobes[i])) return true;
        return false;
    }

    GLINT_HD Color eval(Vec3 wo_world, Vec3 wi_world,
                        TransportMode mode = TransportMode::kRadiance) const {
        const Directions d = directions(wo_world, wi_world);
        const LayerDimming dim = dimming(d);
        Color f(0.0f);
        for (int i = 0; i < count; ++i) {
            const bool coat_lobe = layers[i] == BsdfLayer::kCoat;
            f += scales[i] * dim.of(layers[i]) *
                 lobe_eval(lobes[i], coat_lobe ? d.wo_coat : d.wo, coat_lobe ? d.wi_coat : d.wi,
                           mode) *
                 (coat_lobe ? d.coat_cosine_ratio : 1.0f);
        }
        return f;
    }

    GLINT_HD float pdf(Vec3 wo_world, Vec3 wi_world) const {
        const Directions d = directions(wo_world, wi_world);
        float pdf = 0.0f, total = 0.0f;
        for (int i = 0; i < count; ++i) {
            const bool coat_lobe = layers[i] == BsdfLayer::kCoat;
            total += weights[i];
            pdf += weights[i] *
                   lobe_pdf(lobes[i], coat_lobe ? d.wo_coat : d.wo, coat_lobe ? d.wi_coat : d.wi);
        }
        return total > 0.0f ? pdf / total : 0.0f;
    }

    // uc picks the lobe (and is reused, rescaled, inside it); u drives the lobe's direction.
    GLINT_HD bool sample(Vec3 wo_world, float uc, Vec2 u, BsdfSample& out,
                         TransportMode mode = TransportMode::kRadiance) const {
        float total = 0.0f;
        for (int i = 0; i < count; ++i) total += weights[i];
        if (!(total > 0.0f)) return false;
        float pick = uc * total;
        int chosen = 0;
        while (chosen + 1 < count && pick >= weights[chosen]) pick -= weights[chosen++];
        const float chosen_probability = weights[chosen] / total;
        float reused = glm::clamp(pick / weights[chosen], 0.0f, 0x1.fffffep-1f);
        const Frame& lobe_frame = layers[chosen] == BsdfLayer::kCoat ? coat_frame : frame;
        LobeSample s;
        if (!lobe_sample(lobes[chosen], lobe_frame.to_local(wo_world), reused, u, mode, s))
            return false;
        out.wi = glm::normalize(lobe_frame.to_world(s.wi));
        out.delta = s.delta;
        if (s.delta) {
            const Directions d = directions(wo_world, out.wi);
            out.f = scales[chosen] * dimming(d).of(layers[chosen]) * s.f;
            out.pdf = s.pdf * chosen_probability;
            return out.pdf > 0.0f;
        }
        out.f = eval(wo_world, out.wi, mode);
        out.pdf = pdf(wo_world, out.wi);
        return out.pdf > 0.0f;
    }

  private:
    struct Directions {
        Vec3 wo, wi;            // in the shading frame
        Vec3 wo_coat, wi_coat;  // in the coat's frame
        // Integrators weigh f by the cosine about the shading normal; a coat lobe's f is
        // defined about the coat's normal, so it carries the ratio of the two cosines.
        float coat_cosine_ratio = 1.0f;
    };
    struct LayerDimming {
        float base = 1.0f, sheen = 1.0f;
        GLINT_HD float of(BsdfLayer layer) const {
            return layer == BsdfLayer::kBase ? base : (layer == BsdfLayer::kSheen ? sheen : 1.0f);
        }
    };

    GLINT_HD Directions directions(Vec3 wo_world, Vec3 wi_world) const {
        Directions d;
        d.wo = frame.to_local(wo_world);
        d.wi = frame.to_local(wi_world);
        d.wo_coat = d.wo;
        d.wi_coat = d.wi;
        if (coat > 0.0f) {
            d.wo_coat = coat_frame.to_local(wo_world);
            d.wi_coat = coat_frame.to_local(wi_world);
            const float shading_cos = std::fabs(d.wi.z);
            d.coat_cosine_ratio = shading_cos > 1e-4f ? std::fabs(d.wi_coat.z) / shading_cos : 0.0f;
        }
        return d;
    }

    GLINT_HD LayerDimming dimming(const Directions& d) const {
        LayerDimming dim;
        if (coat > 0.0f) {
            auto clear = [&](float cos_theta) {
                return 1.0f - coat * fresnel_dielectric(glm::min(std::fabs(cos_theta), 1.0f),
                                                        1.0f / coat_eta);
            };
            dim.sheen = clear(d.wo_coat.z) * clear(d.wi_coat.z);
        }
        dim.base = dim.sheen;
        if (sheen > 0.0f) {
            auto scaling = [&](float cos_theta) {
                return 1.0f -
                       sheen * glm::min(1.0f, sheen_albedo(std::fabs(cos_theta), sheen_roughness));
            };
            dim.base *= glm::min(scaling(d.wo.z), scaling(d.wi.z));
        }
        return dim;
    }
};

}  // namespace glint
