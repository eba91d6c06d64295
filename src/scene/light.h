#pragma once

#include "core/math.h"

namespace glint {

enum class LightType { kPoint, kDirectional, kSpot };

// A punctual light. Intensity follows DESIGN.md's brightness convention: a Lambertian surface of
// albedo ρ at distance d from a point light of intensity I has radiance ρ·I·cosθ·attenuation(d).
struct Light {
    LightType type = LightType::kPoint;
    Vec3 position{0.0f};  // world space; point and spot
    Vec3 direction{0.0f, -1.0f,
                   0.0f};  // world space, unit, the way light travels; directional and spot
    Color color{1.0f};
    float intensity = 1.0f;
    Color ambient{0.0f};   // classic per-light ambient colour
    Color specular{1.0f};  // classic per-light specular colour
    // 1 / (c + l·d + q·d²): (0, 0, 1) is the inverse square law, (1, 0, 0) no falloff.
    Vec3 attenuation{0.0f, 0.0f, 1.0f};
    float inner_cone = 0.0f;        // radians from the axis, full intensity inside; spot
    float outer_cone = kPi / 4.0f;  // radians from the axis, dark outside; spot
    float range = 0.0f;             // 0: unlimited (glTF's range)
};

}  // namespace glint
