#pragma once

#include <vector>

#include "core/math.h"
#include "scene/scene.h"
#include "scene/texture.h"

namespace glint {

// One emissive triangle in world space, sampled uniformly by area for direct lighting. With an
// emission texture, `radiance` (the material's factor, which decides how often the triangle is
// chosen) is scaled by the texel at each point, from the corners' texture coordinates.
struct EmissiveTriangle {
    Vec3 p0, e1, e2;
    Vec3 normal;  // unit, the emitting (front) side
    float area;
    Color radiance;
    bool two_sided;
    int32_t texture = -1;
    Mat3 uv_transform{1.0f};
    Vec2 uv[3]{Vec2(0.0f), Vec2(0.0f), Vec2(0.0f)};
};

// Every triangle of every mesh or polygon instance whose material emits, and the twelve of every
// emissive box (spheres are lights of their own, sphere_lights.h).
std::vector<EmissiveTriangle> collect_emissive_triangles(const Scene& scene);

// The radiance the triangle emits at its point for (u, v) (triangle_point's parameters).
// `Textures` indexes to textures: the scene's vector, or an array of TextureView.
template <typename Textures>
GLINT_HD Color emitted_radiance(const EmissiveTriangle& t, const Textures& textures, float u,
                                float v) {
    if (t.texture < 0) return t.radiance;
    float s = std::sqrt(u);
    Vec2 uv = (1.0f - s) * t.uv[0] + (s * (1.0f - v)) * t.uv[1] + (s * v) * t.uv[2];
    Vec3 st = t.uv_transform * Vec3(uv, 1.0f);
    if (!is_finite(st)) return t.radiance;
    return t.radiance * Color(sample_texture(textures[size_t(t.texture)], Vec2(st)));
}

// The triangle's point for (u, v) in [0, 1)²: uniform by area when (u, v) is uniform
// (b0 = 1 − √u, b1 = √u·(1 − v), b2 = √u·v), and stratified when (u, v) is.
GLINT_HD inline Vec3 triangle_point(const EmissiveTriangle& t, float u, float v) {
    float s = std::sqrt(u);
    return t.p0 + (s * (1.0f - v)) * t.e1 + (s * v) * t.e2;
}

}  // namespace glint
