#pragma once

#include <algorithm>

#include "core/frame.h"
#include "core/math.h"

namespace glint {

// Sampling routines shared by the physically based integrators; every one maps uniform numbers
// in [0, 1)² to a direction or point and has a matching density.

// Uniform on the unit disk by Shirley and Chiu's concentric mapping, which keeps strata compact.
GLINT_HD inline Vec2 sample_concentric_disk(Vec2 u) {
    Vec2 d = 2.0f * u - Vec2(1.0f);
    if (d.x == 0.0f && d.y == 0.0f) return Vec2(0.0f);
    float r, theta;
    if (std::fabs(d.x) > std::fabs(d.y)) {
        r = d.x;
        theta = (kPi / 4.0f) * (d.y / d.x);
    } else {
        r = d.y;
        theta = kPi / 2.0f - (kPi / 4.0f) * (d.x / d.y);
    }
    return r * Vec2(std::cos(theta), std::sin(theta));
}

// Cosine-weighted direction about +z (Malley's method), pdf cosθ/π.
GLINT_HD inline Vec3 sample_cosine_hemisphere(Vec2 u) {
    Vec2 disk = sample_concentric_disk(u);
    return Vec3(disk, std::sqrt(std::max(0.0f, 1.0f - glm::dot(disk, disk))));
}

GLINT_HD inline Vec3 sample_uniform_sphere(Vec2 u) {
    float z = 1.0f - 2.0f * u.x;
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    float phi = 2.0f * kPi * u.y;
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}
inline constexpr float kUniformSpherePdf = 1.0f / (4.0f * kPi);

// Veach's power heuristic (β = 2) for the sample of the strategy with density `f` against one
// of density `g`.
GLINT_HD inline float power_heuristic(float f, float g) {
    if (f == kInfinity) return 1.0f;
    float f2 = f * f, g2 = g * g;
    return f2 + g2 > 0.0f ? f2 / (f2 + g2) : 0.0f;
}

GLINT_HD inline float luminance(Color c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// Russian roulette, the same for every integrator: from vertex kRouletteStartDepth on, a path
// survives with probability max(0.05, its throughput's largest component) (at most 1), and a
// survivor's throughput is divided by that probability, so the estimate stays unbiased. `u` is
// uniform in [0, 1); returns false when the path ends.
inline constexpr int kRouletteStartDepth = 3;
GLINT_HD inline bool survives_roulette(Color& throughput, float u) {
    float survive = std::min(1.0f, std::max(0.05f, max_component(throughput)));
    if (u >= survive) return false;
    throughput /= survive;
    return true;
}

}  // namespace glint
