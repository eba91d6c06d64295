#pragma once

#include "core/math.h"
#include "scene/material.h"
#include "scene/texture.h"

namespace glint {

// What a material's textures and the vertex colour say at one surface point: the factors the
// material's own values are scaled by (all 1, and the normal +z, without textures).
struct SurfaceTexels {
    Color base{1.0f};  // base colour texture × vertex colour
    float alpha = 1.0f;
    float roughness = 1.0f, metallic = 1.0f;
    Color emission{1.0f};
    float occlusion = 1.0f;         // 1 + strength·(R − 1)
    Vec3 normal{0.0f, 0.0f, 1.0f};  // tangent space, x and y scaled by the normal scale
};

// The base-colour multiplier alone (texture × vertex colour), for the classic shading.
template <typename Textures>
GLINT_HD Color base_color_texel(const Material& m, const Textures& textures,
                                const SurfaceCoordinates& at) {
    return Color(material_texel(m.base_color_map, textures, at, Vec4(1.0f))) * Color(at.color);
}

// Every texel of a material at one point, through `lookup(const TextureRef&, Vec4 fallback)
// -> Vec4`, which reads one texture (or returns the fallback without one): level 0 for the ray
// tracers, the mipmap pyramid at the pixel's footprint for the rasterizer.
template <typename Lookup>
GLINT_HD SurfaceTexels read_surface_texels(const Material& m, Vec4 vertex_color, Lookup&& lookup) {
    SurfaceTexels out;
    const Vec4 base = lookup(m.base_color_map, Vec4(1.0f));
    out.base = Color(base) * Color(vertex_color);
    out.alpha = base.w * vertex_color.w;
    const Vec4 mr = lookup(m.metallic_roughness_map, Vec4(1.0f));
    out.roughness = mr.y;
    out.metallic = mr.z;
    out.emission = Color(lookup(m.emission_map, Vec4(1.0f)));
    if (m.occlusion_map.texture >= 0)
        out.occlusion =
            1.0f + m.occlusion_strength * (lookup(m.occlusion_map, Vec4(1.0f)).x - 1.0f);
    if (m.normal_map.texture >= 0) {
        Vec3 n = 2.0f * Vec3(lookup(m.normal_map, Vec4(0.5f, 0.5f, 1.0f, 1.0f))) - Vec3(1.0f);
        n.x *= m.normal_scale;
        n.y *= m.normal_scale;
        float len = glm::length(n);
        if (len > 0.0f && n.z > 0.0f) out.normal = n / len;
    }
    return out;
}

template <typename Textures>
GLINT_HD SurfaceTexels surface_texels(const Material& m, const Textures& textures,
                                      const SurfaceCoordinates& at) {
    return read_surface_texels(m, at.color, [&](const TextureRef& ref, Vec4 fallback) {
        return material_texel(ref, textures, at, fallback);
    });
}

// The shading normal a tangent-space normal `mapped` gives about unit normal n, with the
// tangent frame (xyz, w = handedness; bitangent = w·(n × t)); n itself without a tangent.
GLINT_HD inline Vec3 perturbed_normal(Vec3 n, Vec4 tangent, Vec3 mapped) {
    if (mapped == Vec3(0.0f, 0.0f, 1.0f) || tangent == Vec4(0.0f)) return n;
    Vec3 t = Vec3(tangent) - glm::dot(Vec3(tangent), n) * n;  // Gram–Schmidt against n
    float len = glm::length(t);
    if (!(len > 0.0f)) return n;
    t /= len;
    Vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
    Vec3 p = mapped.x * t + mapped.y * b + mapped.z * n;
    float plen = glm::length(p);
    return plen > 0.0f ? p / plen : n;
}

}  // namespace glint
