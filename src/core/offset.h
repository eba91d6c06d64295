#pragma once

#include <cstdint>
#include <cstring>

#include "core/math.h"
#include "core/ray.h"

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

// The shadow ray between two surface points, each stepped off its own surface towards the
// other. Its parameter stops short of the far end by pbrt's shadow epsilon (t < 1 − 10⁻⁴): an
// accelerator that intersects in single precision relative to the ray's length (Embree) puts
// the far surface itself at t ≤ 1 when the ray is long and its end lies only the tiny absolute
// step off a surface through a coordinate plane (a light at z = 0 seen from 500 units away).
GLINT_HD inline Ray shadow_ray_between(Vec3 from, Vec3 from_normal, Vec3 to, Vec3 to_normal) {
    Vec3 a = offset_ray_origin(from, from_normal, to - from);
    Vec3 b = offset_ray_origin(to, to_normal, from - to);
    return Ray{a, b - a, 0.0f, 1.0f - 1e-4f};
}

}  // namespace glint
