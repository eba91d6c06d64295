#pragma once

#include "shading/bsdf_lobes.h"

namespace glint {

struct BsdfSample {
    Vec3 wi{0.0f};  // world space, unit
    Color f{0.0f};  // the BSDF value along wi (the sum of every non-delta lobe, or the delta one)
    float pdf = 0.0f;
    bool delta = false;
};

// A material's scattering at one surface point: a weighted set of lobes in the shading frame.
// Sampling picks a lobe in proportion to its selection weight (an estimate of its albedo) and
// reports the density of the whole mixture, so that MIS sees one BSDF.
struct Bsdf {
    static constexpr int kMaxLobes = 4;
    Frame frame;  // z: the shading normal on the front side
    Lobe lobes[kMaxLobes];
    float scales[kMaxLobes] = {};   // each lobe's share of the material: its values are scaled
    float weights[kMaxLobes] = {};  // how often sampling picks it
    int count = 0;

    GLINT_HD void add(const Lobe& lobe, float scale, float weight) {
        if (!(scale > 0.0f) || !(weight > 0.0f) || count == kMaxLobes) return;
        lobes[count] = lobe;
        scales[count] = scale;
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
        Vec3 wo = frame.to_local(wo_world), wi = frame.to_local(wi_world);
        Color f(0.0f);
        for (int i = 0; i < count; ++i) f += scales[i] * lobe_eval(lobes[i], wo, wi, mode);
        return f;
    }

    GLINT_HD float pdf(Vec3 wo_world, Vec3 wi_world) const {
        Vec3 wo = frame.to_local(wo_world), wi = frame.to_local(wi_world);
        float pdf = 0.0f, total = 0.0f;
        for (int i = 0; i < count; ++i) {
            total += weights[i];
            pdf += weights[i] * lobe_pdf(lobes[i], wo, wi);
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
        Vec3 wo = frame.to_local(wo_world);
        LobeSample s;
        if (!lobe_sample(lobes[chosen], wo, reused, u, mode, s)) return false;
        out.wi = glm::normalize(frame.to_world(s.wi));
        out.delta = s.delta;
        if (s.delta) {
            out.f = scales[chosen] * s.f;
            out.pdf = s.pdf * chosen_probability;
            return out.pdf > 0.0f;
        }
        out.f = eval(wo_world, out.wi, mode);
        out.pdf = pdf(wo_world, out.wi);
        return out.pdf > 0.0f;
    }
};

}  // namespace glint
