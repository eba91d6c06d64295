#pragma once

#include <vector>

#include "core/math.h"
#include "scene/scene.h"
#include "shading/sampling.h"

namespace glint {

// An emissive sphere instance, a light sampled uniformly by area in its object space. Under a
// linear transform M the world area element is |det M|·|M⁻ᵀn| times the object one (n the unit
// object normal), so the world density at a point is known exactly even for an ellipsoid.
struct EmissiveSphere {
    uint32_t instance;
    Mat4 world_from_object;
    Mat3 normal_from_object;  // M⁻ᵀ
    Mat4 object_from_world;
    float det;  // |det M|
    Vec3 center;
    float radius;
    Color radiance;
    bool two_sided;
    float area;  // world area: exact for similarity transforms, an estimate otherwise

    // World area density at the point whose unit object-space normal is n.
    GLINT_HD float area_pdf(Vec3 object_normal) const {
        float stretch = det * glm::length(normal_from_object * object_normal);
        return stretch > 0.0f ? 1.0f / (4.0f * kPi * radius * radius * stretch) : 0.0f;
    }

    // A point uniform by object area, with its unit world normal and world area density.
    GLINT_HD Vec3 sample(Vec2 u, Vec3& normal, float& pdf) const {
        const Vec3 d = sample_uniform_sphere(u);
        normal = glm::normalize(normal_from_object * d);
        pdf = area_pdf(d);
        return Vec3(world_from_object * Vec4(center + radius * d, 1.0f));
    }

    // The area density at world point p on the sphere (for the BSDF-sampled hits MIS weighs).
    GLINT_HD float area_pdf_at(Vec3 p) const {
        Vec3 d = Vec3(object_from_world * Vec4(p, 1.0f)) - center;
        float len = glm::length(d);
        return len > 0.0f ? area_pdf(d / len) : 0.0f;
    }
};

// Every sphere instance whose material emits.
std::vector<EmissiveSphere> collect_emissive_spheres(const Scene& scene);

}  // namespace glint
