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
    float transmission = 1.0f;
    float clearcoat = 1.0f, clearcoat_roughness = 1.0f;
    Vec3 clearcoat_normal{0.0f, 0.0f, 1.0f};
    Color sheen_color{1.0f};
    float sheen_roughness = 1.0f;
    float specular = 1.0f;
    Color specular_color{1.0f};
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
    auto tangent_normal = [&](const TextureRef& map, float scale, Vec3& normal) {
        if (map.texture < 0) return;
        Vec3 n = 2.0f * Vec3(lookup(map, Vec4(0.5f, 0.5f, 1.0f, 1.0f))) - Vec3(1.0f);
        n.x *= scale;
        n.y *= scale;
        float len = glm::length(n);
        if (len > 0.0f && n.z > 0.0f) normal = n / len;
    };
    tangent_normal(m.normal_map, m.normal_scale, out.normal);
    if (!m.metallic_roughness) return out;
    out.transmission = lookup(m.transmission_map, Vec4(1.0f)).x;
    const ClearcoatLayer& coat = m.clearcoat;
    if (coat.factor > 0.0f) {
        out.clearcoat = lookup(coat.factor_map, Vec4(1.0f)).x;
        out.clearcoat_roughness = lookup(coat.roughness_map, Vec4(1.0f)).y;
        tangent_normal(coat.normal_map, coat.normal_scale, out.clearcoat_normal);
    }
    if (max_component(m.sheen.color) > 0.0f) {
        out.sheen_color = Color(lookup(m.sheen.color_map, Vec4(1.0f)));
        out.sheen_roughness = lookup(m.sheen.roughness_map, Vec4(1.0f)).w;
    }
    out.specular = lookup(m.specular_layer.factor_map, Vec4(1.0f)).w;
    out.specular_color = Color(lookup(m.specular_layer.color_map, Vec4(1.0f)));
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

// The normals a material shades with at one point: the shading normal (normal map applied) and
// the clear coat's (its own normal map applied), both on the side being lit.
struct SurfaceNormals {
    Vec3 shading, coat;

    GLINT_HD SurfaceNormals flipped() const { return {-shading, -coat}; }
    // Both turned to the side `towards` is on, as seen from the shading normal.
    GLINT_HD SurfaceNormals facing(Vec3 towards) const {
        return glm::dot(shading, towards) < 0.0f ? flipped() : *this;
    }
};

// Both normals from the interpolated unit normal n and tangent (none: zero).
GLINT_HD inline SurfaceNormals surface_normals(Vec3 n, Vec4 tangent, const SurfaceTexels& t) {
    return {perturbed_normal(n, tangent, t.normal),
            perturbed_normal(n, tangent, t.clearcoat_normal)};
}

}  // namespace glint
