#pragma once

#include "core/math.h"
#include "scene/fog_settings.h"

// Every fog model, once, for the rasterizer and the ray tracer alike.

namespace glint {

// The fog factor f ∈ [0, 1] (1: clear) at distance d:
// linear (end − d)/(end − start), exp e^(−d·density), exp² e^(−(d·density)²).
GLINT_HD inline float fog_factor(const FogSettings& fog, float d) {
    if (fog.mode == FogMode::kNone) return 1.0f;
    if (d == kInfinity) return fog.mode == FogMode::kLinear || fog.density > 0.0f ? 0.0f : 1.0f;
    float f = 1.0f;
    switch (fog.mode) {
        case FogMode::kNone:
            return 1.0f;
        case FogMode::kLinear:
            f = fog.end != fog.start ? (fog.end - d) / (fog.end - fog.start)
                                     : (d < fog.end ? 1.0f : 0.0f);
            break;
        case FogMode::kExp:
            f = std::exp(-d * fog.density);
            break;
        case FogMode::kExp2: {
            float x = d * fog.density;
            f = std::exp(-x * x);
            break;
        }
    }
    return glm::clamp(f, 0.0f, 1.0f);
}

// C = f·C_surface + (1 − f)·C_fog
GLINT_HD inline Color blend_fog(Color surface, float f, Color fog_color) {
    return f * surface + (1.0f - f) * fog_color;
}

// What the distance measures need to know of the camera.
struct FogView {
    Vec3 eye;
    Mat4 view_from_world;
    Mat4 clip_from_world;
};

// The fog distance of world point p for the settings' measure.
GLINT_HD inline float fog_distance(const FogSettings& fog, const FogView& view, Vec3 p) {
    switch (fog.distance) {
        case FogDistance::kDeviceDepth: {
            Vec4 c = view.clip_from_world * Vec4(p, 1.0f);
            return c.z / c.w * 0.5f + 0.5f;
        }
        case FogDistance::kViewDepth:
            return -(view.view_from_world * Vec4(p, 1.0f)).z;
        case FogDistance::kRange:
            return glm::length(p - view.eye);
        case FogDistance::kPlane:
            return std::fabs(glm::dot(Vec3(fog.plane), p) + fog.plane.w);
    }
    return 0.0f;
}

// ∫ density·e^(−falloff·(o.y + t·d.y − height)) dt over t ∈ [t0, t1], for unit d, in closed form.
GLINT_HD inline float height_fog_optical_depth(const HeightFogLayer& layer, Vec3 origin,
                                               Vec3 direction, float t0, float t1) {
    if (!(t1 > t0) || layer.density <= 0.0f) return 0.0f;
    float k = layer.falloff * direction.y;
    float at_origin = layer.density * std::exp(-layer.falloff * (origin.y - layer.height));
    float length = t1 - t0;
    // (e^(−k·t0) − e^(−k·t1))/k, written with expm1 so that it stays exact as k → 0.
    float integral = std::fabs(k * length) < 1e-5f ? length * (1.0f - 0.5f * k * length)
                                                   : -std::expm1(-k * length) / k;
    return at_origin * std::exp(-k * t0) * integral;
}

// The optical depth of every layer over the segment from `origin` along unit `direction`
// between distances `from` and `to` (∞ for the background): ∞ where it does not converge.
GLINT_HD inline float height_fog_optical_depth(const HeightFog& fog, Vec3 origin, Vec3 direction,
                                               float from, float to) {
    float optical = 0.0f;
    for (int i = 0; i < fog.layer_count && i < 2; ++i) {
        const HeightFogLayer& layer = fog.layers[i];
        if (layer.density <= 0.0f) continue;
        // Looking up at infinity the integral converges; level or downwards it does not.
        float end = to;
        if (!std::isfinite(end)) {
            if (!(layer.falloff * direction.y > 0.0f)) return kInfinity;
            end = from + 80.0f / (layer.falloff * direction.y);  // e^−80: nothing left
        }
        optical += height_fog_optical_depth(layer, origin, direction, from, end);
    }
    return optical;
}

// How much of the segment from `origin` along unit `direction` to distance `distance` (∞ for
// the background) is height fog, in [0, max_opacity]: the share that hides the surface and
// takes the `inscattering` colour.
GLINT_HD inline float height_fog_amount(const HeightFog& fog, Vec3 origin, Vec3 direction,
                                        float distance) {
    if (!fog.enabled) return 0.0f;
    if (fog.cutoff_distance > 0.0f && distance > fog.cutoff_distance) return 0.0f;
    const float optical =
        height_fog_optical_depth(fog, origin, direction, fog.start_distance, distance);
    return glm::clamp(1.0f - std::exp(-optical), 0.0f, fog.max_opacity);
}

// The light the fog scatters towards the eye from the directional light, added on top (Unreal's
// directional inscattering): the lobe around the light, times the fogged share of the segment
// beyond `directional_start_distance` — its own start, and not capped at max_opacity.
GLINT_HD inline Color height_fog_directional(const HeightFog& fog, Vec3 origin, Vec3 direction,
                                             float distance, Vec3 light_direction) {
    if (!fog.enabled || max_component(fog.directional_inscattering) <= 0.0f) return Color(0.0f);
    if (fog.cutoff_distance > 0.0f && distance > fog.cutoff_distance) return Color(0.0f);
    const float cos_angle = glm::max(0.0f, glm::dot(direction, -light_direction));
    const float optical =
        height_fog_optical_depth(fog, origin, direction, fog.directional_start_distance, distance);
    return fog.directional_inscattering * std::pow(cos_angle, fog.directional_exponent) *
           (1.0f - std::exp(-optical));
}

// Everything fog does to a surface colour seen at distance measure `d` (already computed) and
// along the eye segment `origin` + t·`direction`, t ∈ [0, segment_length].
struct FogContext {
    const FogSettings* settings;
    Vec3 light_direction{0.0f, -1.0f, 0.0f};  // the first directional light's, for inscattering
    bool has_light = false;
};

GLINT_HD inline Color apply_height_fog(const FogContext& ctx, Color surface, Vec3 origin,
                                       Vec3 direction, float segment_length) {
    const HeightFog& h = ctx.settings->height;
    const float amount = height_fog_amount(h, origin, direction, segment_length);
    Color c = amount > 0.0f ? surface * (1.0f - amount) + h.inscattering * amount : surface;
    if (ctx.has_light)
        c += height_fog_directional(h, origin, direction, segment_length, ctx.light_direction);
    return c;
}

}  // namespace glint
