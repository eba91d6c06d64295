#pragma once

#include "core/math.h"
#include "scene/light.h"

namespace glint {

// What a punctual light delivers at a point: the unit direction towards it, the distance (∞
// for directional lights) and the irradiance-like factor I·colour·attenuation·spot falloff, in
// DESIGN.md's convention (a Lambertian surface of albedo ρ reflects ρ·factor·cosθ).
struct LightSample {
    Vec3 to_light{0.0f};
    float distance = kInfinity;
    Color intensity{0.0f};
    Color ambient{0.0f};   // the light's classic ambient term, attenuated
    Color specular{0.0f};  // the light's classic specular colour, attenuated
};

// 1 / (c + l·d + q·d²)
GLINT_HD inline float light_attenuation(Vec3 clq, float d) {
    float denominator = clq.x + clq.y * d + clq.z * d * d;
    return denominator > 0.0f ? 1.0f / denominator : 0.0f;
}

// Full intensity inside the inner cone, none outside the outer one, and in between the squared
// linear ramp in the cosine that KHR_lights_punctual recommends.
GLINT_HD inline float spot_falloff(const Light& light, Vec3 from_light) {
    float cos_angle = glm::dot(from_light, light.direction);
    float cos_outer = std::cos(light.outer_cone), cos_inner = std::cos(light.inner_cone);
    if (cos_angle <= cos_outer) return 0.0f;
    if (cos_angle >= cos_inner || cos_inner <= cos_outer) return 1.0f;
    float x = (cos_angle - cos_outer) / (cos_inner - cos_outer);
    return x * x;
}

GLINT_HD inline LightSample sample_light(const Light& light, Vec3 p) {
    LightSample s;
    float factor = 1.0f;
    if (light.type == LightType::kDirectional) {
        s.to_light = -light.direction;
    } else {
        Vec3 d = light.position - p;
        s.distance = glm::length(d);
        if (!(s.distance > 0.0f)) return s;
        s.to_light = d / s.distance;
        factor = light_attenuation(light.attenuation, s.distance);
        if (light.range > 0.0f && s.distance > light.range) factor = 0.0f;
        if (light.type == LightType::kSpot) factor *= spot_falloff(light, -s.to_light);
    }
    s.intensity = light.color * (light.intensity * factor);
    s.ambient = light.ambient * factor;
    s.specular = light.specular * (light.intensity * factor);
    return s;
}

}  // namespace glint
