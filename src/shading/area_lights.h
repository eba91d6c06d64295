#pragma once

#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace glint {

// One emissive triangle in world space, sampled uniformly by area for direct lighting.
struct EmissiveTriangle {
    Vec3 p0, e1, e2;
    Vec3 normal;  // unit, the emitting (front) side
    float area;
    Color radiance;
    bool two_sided;
};

// Every triangle of every mesh or polygon instance whose material emits (spheres and boxes with
// emission show it when seen but do not light other surfaces yet).
std::vector<EmissiveTriangle> collect_emissive_triangles(const Scene& scene);

// The triangle's point for (u, v) in [0, 1)²: uniform by area when (u, v) is uniform
// (b0 = 1 − √u, b1 = √u·(1 − v), b2 = √u·v), and stratified when (u, v) is.
GLINT_HD inline Vec3 triangle_point(const EmissiveTriangle& t, float u, float v) {
    float s = std::sqrt(u);
    return t.p0 + (s * (1.0f - v)) * t.e1 + (s * v) * t.e2;
}

}  // namespace glint
