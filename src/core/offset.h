#pragma once

#include <cstdint>
#include <cstring>

#include "core/math.h"

namespace glint {

namespace detail {
GLINT_HD inline float add_ulps(float value, int32_t ulps) {
    int32_t bits;
    std::memcpy(&bits, &value, 4);
    bits += value < 0.0f ? -ulps : ulps;
    float out;
    std::memcpy(&out, &bits, 4);
    return out;
}
}  // namespace detail

// Moves a surface point off the surface, to the side `direction` leaves on, by an amount that
// grows with the point's magnitude (Wächter & Binder, Ray Tracing Gems ch. 6): a fixed number of
// float steps away from the plane, and a tiny absolute step near the origin where steps are
// denormal. One global epsilon would be too small far from the origin (shadow acne) and too
// large near it (light leaks); this works at any scene scale.
GLINT_HD inline Vec3 offset_ray_origin(Vec3 p, Vec3 geometric_normal, Vec3 direction) {
    constexpr float kOrigin = 1.0f / 32.0f, kFloatScale = 1.0f / 65536.0f, kIntScale = 256.0f;
    Vec3 n = glm::dot(geometric_normal, direction) < 0.0f ? -geometric_normal : geometric_normal;
    Vec3 out;
    for (int a = 0; a < 3; ++a) {
        // Integer steps on the float's bit pattern: for negative values the pattern grows
        // towards −∞, so the step's sign flips there (add_ulps does that).
        float stepped = detail::add_ulps(p[a], int32_t(kIntScale * n[a]));
        out[a] = std::fabs(p[a]) < kOrigin ? p[a] + kFloatScale * n[a] : stepped;
    }
    return out;
}

}  // namespace glint
