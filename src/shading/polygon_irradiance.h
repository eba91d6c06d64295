#pragma once

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glint {

// ∫ cos θ dω over the part of a planar convex polygon (world-space corners, either winding) above
// the plane through p with unit normal n: the irradiance a polygon of unit radiance gives p, in
// closed form (Lambert's formula: each edge adds its angle seen from p times the cosine of its
// plane's normal with n, after the polygon is clipped to the horizon). It is the integral of the
// clamped cosine that Linearly Transformed Cosines (Heitz et al. 2016) evaluate for every lobe
// once transformed; for a Lambertian surface no transform is needed.
inline float polygon_cosine_integral(Vec3 p, Vec3 n, const Vec3* corners, int count) {
    constexpr int kMax = 8;
    // Clip to the upper hemisphere, in coordinates about p.
    Vec3 in[kMax], out[kMax + 1];
    int m = 0;
    for (int i = 0; i < count && i < kMax; ++i) in[i] = corners[i] - p;
    count = std::min(count, kMax);
    for (int i = 0; i < count; ++i) {
        const Vec3 a = in[i], b = in[(i + 1) % count];
        const float da = glm::dot(a, n), db = glm::dot(b, n);
        if (da >= 0.0f) out[m++] = a;
        if ((da >= 0.0f) != (db >= 0.0f) && m <= kMax) out[m++] = a + (b - a) * (da / (da - db));
    }
    if (m < 3) return 0.0f;
    float sum = 0.0f;
    for (int i = 0; i < m; ++i) {
        const Vec3 a = glm::normalize(out[i]), b = glm::normalize(out[(i + 1) % m]);
        const Vec3 c = glm::cross(a, b);
        const float sine = glm::length(c);
        if (!(sine > 0.0f)) continue;
        // The edge's angle from atan2: acos loses its digits for the short edges of far lights.
        sum += std::atan2(sine, glm::dot(a, b)) * glm::dot(c / sine, n);
    }
    return 0.5f * std::abs(sum);
}

}  // namespace glint
