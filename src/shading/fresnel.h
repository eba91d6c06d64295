#pragma once

#include "core/math.h"

namespace glint {

// Unpolarised Fresnel reflectance of a smooth dielectric boundary, exact; `eta` is the ratio of
// the indices (incident side over transmitted side) and cos_i the cosine on the incident side.
// 1 for total internal reflection.
GLINT_HD inline float fresnel_dielectric(float cos_i, float eta) {
    cos_i = glm::clamp(cos_i, 0.0f, 1.0f);
    float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
    if (sin2_t >= 1.0f) return 1.0f;
    float cos_t = std::sqrt(1.0f - sin2_t);
    float r_parallel = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    float r_perpendicular = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return 0.5f * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

// Snell's law: the refracted direction of unit `incident` through a surface with unit normal `n`
// facing the incident side; false on total internal reflection.
GLINT_HD inline bool refract_direction(Vec3 incident, Vec3 n, float eta, Vec3& refracted) {
    float cos_i = -glm::dot(incident, n);
    float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
    if (sin2_t >= 1.0f) return false;
    float cos_t = std::sqrt(1.0f - sin2_t);
    refracted = glm::normalize(eta * incident + (eta * cos_i - cos_t) * n);
    return true;
}

GLINT_HD inline Vec3 reflect_direction(Vec3 incident, Vec3 n) {
    return incident - 2.0f * glm::dot(incident, n) * n;
}

}  // namespace glint
