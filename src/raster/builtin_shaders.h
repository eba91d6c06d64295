#pragma once

#include "raster/shader.h"
#include "scene/scene.h"
#include "shading/classic_shading.h"
#include "shading/image_based_lighting.h"
#include "shading/mip_texture.h"

namespace glint {

// Uniforms every built-in shader shares: the camera, one draw's material and the scene (lights,
// global ambient, textures). Vertices arrive in world space (RasterRenderer places them); the
// clip position is taken from the offset to the eye, so that precision does not drop with the
// distance from the world's origin and equal world points get equal clip positions in every
// draw.
struct ShaderUniforms {
    Mat4 clip_from_eye_offset;  // projection × the view's rotation (no translation)
    Vec3 eye;                   // world space
    const Material* material;
    const Scene* scene;
    const std::vector<MipTexture>* mips;  // scene->textures with their mipmaps
    // The specular term's view vector when the viewer is infinitely far (RenderSettings::
    // local_viewer false): the camera's unit backward axis; zero for a local viewer.
    Vec3 infinite_viewer;
    const ImageBasedLighting* environment = nullptr;  // the scene's map; null without one

    Vec3 world_position(const VertexInput& in) const { return in.position; }
    Vec3 world_normal(const VertexInput& in) const { return in.normal; }
    Vec4 clip_position(const VertexInput& in) const {
        return clip_from_eye_offset * Vec4(in.position - eye, 1.0f);
    }
    // The vertex function of the shaders whose only varyings are the texture coordinates.
    ClipVertex uv_vertex(const VertexInput& in) const {
        return {clip_position(in), {{in.uv.x, in.uv.y}}};
    }
    // The base-colour texel at uv, trilinearly filtered for the uv derivatives per pixel (zero
    // derivatives: the full-resolution level, bilinear).
    Color texel(Vec2 uv, Vec2 duv_dx = Vec2(0.0f), Vec2 duv_dy = Vec2(0.0f)) const {
        if (material->base_color_texture < 0) return Color(1.0f);
        const Mat3& m = material->base_color_uv_transform;
        Vec2 st(m * Vec3(uv, 1.0f)), st_dx(m * Vec3(duv_dx, 0.0f)), st_dy(m * Vec3(duv_dy, 0.0f));
        const MipTexture& t = (*mips)[size_t(material->base_color_texture)];
        return Color(
            t.sample(st, mip_lod(st_dx, st_dy, t.levels()[0].width, t.levels()[0].height)));
    }
    bool textured() const { return material->base_color_texture >= 0; }
    ClassicSurface surface(Color texel_color) const {
        return {material->ambient * texel_color, material->diffuse * texel_color,
                material->specular, material->shininess};
    }
};

// Light from the environment map by image-based lighting: irradiance for the diffuse part and
// the split sum for the glossy one, unshadowed (as the ambient term is). Classic materials: the
// diffuse reflectance, and a glossy lobe of constant colour `specular` and GGX roughness
// (2 / (shininess + 2))^¼ (the α that `path` gives them, α = roughness²). Metallic-roughness
// materials: Schlick's F0 = mix(0.04, base, metallic), the diffuse base (1 − metallic) dimmed
// by what the dielectric coat reflects.
inline Color environment_lighting(const ShaderUniforms& u, Vec3 p, Vec3 n, Color texel) {
    const Material& m = *u.material;
    const ImageBasedLighting& ibl = *u.environment;
    const Vec3 v = glm::normalize(u.eye - p);
    const float n_dot_v = std::max(1e-4f, glm::dot(n, v));
    const Vec3 r = 2.0f * glm::dot(n, v) * n - v;
    const Color e = ibl.irradiance(n) / kPi;
    if (m.metallic_roughness) {
        const Color base = glm::clamp(m.base_color * texel, 0.0f, 1.0f);
        const float metal = std::clamp(m.metallic, 0.0f, 1.0f);
        const float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
        const Vec2 ab = ibl.specular_albedo(n_dot_v, roughness);
        const Color f0 = glm::mix(Color(0.04f), base, metal);
        const float coat = 0.04f * ab.x + ab.y;
        return ibl.prefiltered_radiance(r, roughness) * (f0 * ab.x + ab.y) +
               base * ((1.0f - metal) * (1.0f - coat)) * e;
    }
    Color out = glm::clamp(m.diffuse * texel, 0.0f, 1.0f) * e;
    if (m.shininess > 0.0f && max_component(m.specular) > 0.0f) {
        const float roughness = std::pow(2.0f / (m.shininess + 2.0f), 0.25f);
        const Vec2 ab = ibl.specular_albedo(n_dot_v, roughness);
        out += glm::clamp(m.specular, 0.0f, 1.0f) * ibl.prefiltered_radiance(r, roughness) *
               (ab.x + ab.y);
    }
    return out;
}

// The fixed-function lighting equation at one point with unit normal n, without shadows
// (rasterizers have none): emission + global ambient·ambient + Σ attenuation·(light ambient·
// ambient + N·L·diffuse + specular). The caller picks the side: two-sided materials light back
// faces with the reversed normal, as OpenGL's two-sided lighting model does.
inline Color classic_lighting(const ShaderUniforms& u, Vec3 p, Vec3 n, Color texel) {
    const Material& m = *u.material;
    if (m.unlit) return m.base_color * texel + m.emission;
    ClassicSurface s = u.surface(texel);
    const Vec3 to_eye =
        u.infinite_viewer == Vec3(0.0f) ? glm::normalize(u.eye - p) : u.infinite_viewer;
    Color out = m.emission + s.ambient * u.scene->ambient_light;
    for (const Light& light : u.scene->lights)
        out += classic_light_term(s, n, to_eye, sample_light(light, p));
    if (u.environment) out += environment_lighting(u, p, n, texel);
    return out;
}

// The base-colour texel of a fragment whose varyings `first` and `first + 1` are the uv.
inline Color fragment_texel(const ShaderUniforms& u, const Fragment& f, int first) {
    auto uv = [first](const Varyings& v) { return Vec2(v.v[first], v.v[first + 1]); };
    return u.texel(uv(f.varyings), uv(f.ddx), uv(f.ddy));
}

// Emission and base colour (texture included), no lighting.
struct UnlitShader {
    static constexpr int kVaryings = 2;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const { return u.uv_vertex(in); }
    bool uses_derivatives() const { return u.textured(); }
    Color pixel(const Fragment& f) const {
        return u.material->base_color * fragment_texel(u, f, 0) + u.material->emission;
    }
};

// Emission plus the global ambient term only.
struct AmbientShader {
    static constexpr int kVaryings = 2;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const { return u.uv_vertex(in); }
    bool uses_derivatives() const { return u.textured(); }
    Color pixel(const Fragment& f) const {
        return u.material->emission +
               u.surface(fragment_texel(u, f, 0)).ambient * u.scene->ambient_light;
    }
};

// Lighting per vertex, as the lecture's vertex shader and OpenGL 2.1's fixed function do it:
// the colour is clamped to [0, 1] at each vertex and interpolated perspective-correctly, and the
// texture modulates it per pixel (GL_MODULATE: sampled at every fragment, not at the vertices,
// so a texture on a few large triangles is not lost). Like GL's two-sided lighting, a two-sided
// material gets a second colour per vertex for the reversed normal, which back faces show.
struct GouraudShader {
    static constexpr int kVaryings = 8;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 p = u.world_position(in), n = u.world_normal(in);
        auto lit = [&](Vec3 normal) {
            return glm::clamp(classic_lighting(u, p, normal, Color(1.0f)), 0.0f, 1.0f);
        };
        Color front = lit(n), back = u.material->one_sided ? Color(0.0f) : lit(-n);
        return {u.clip_position(in),
                {{front.x, front.y, front.z, back.x, back.y, back.z, in.uv.x, in.uv.y}}};
    }
    bool uses_derivatives() const { return u.textured(); }
    Color pixel(const Fragment& f) const {
        const float* c = f.varyings.v + (f.front_facing ? 0 : 3);
        return Color(c[0], c[1], c[2]) * fragment_texel(u, f, 6);  // × 1 without a texture
    }
};

// The same equation per pixel, from interpolated world position, normal and uv; the texture is
// filtered trilinearly with the uv derivatives.
struct PhongShader {
    static constexpr int kVaryings = 8;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 p = u.world_position(in), n = u.world_normal(in);
        return {u.clip_position(in), {{p.x, p.y, p.z, n.x, n.y, n.z, in.uv.x, in.uv.y}}};
    }
    bool uses_derivatives() const { return u.textured(); }
    Color pixel(const Fragment& f) const {
        const Varyings& v = f.varyings;
        Vec3 n(v.v[3], v.v[4], v.v[5]);
        float len = glm::length(n);
        if (len > 0.0f) n /= len;
        return classic_lighting(u, Vec3(v.v[0], v.v[1], v.v[2]), f.front_facing ? n : -n,
                                fragment_texel(u, f, 6));
    }
};

// Debug views: the world-space normal, the distance from the eye, the texture coordinates.
struct NormalsShader {
    static constexpr int kVaryings = 3;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 n = u.world_normal(in);
        return {u.clip_position(in), {{n.x, n.y, n.z}}};
    }
    Color pixel(const Fragment& f) const {
        const Varyings& v = f.varyings;
        return glm::normalize(Vec3(v.v[0], v.v[1], v.v[2]));
    }
};

struct DepthShader {
    static constexpr int kVaryings = 3;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 p = u.world_position(in);
        return {u.clip_position(in), {{p.x, p.y, p.z}}};
    }
    Color pixel(const Fragment& f) const {
        const Varyings& v = f.varyings;
        return Color(glm::length(Vec3(v.v[0], v.v[1], v.v[2]) - u.eye));
    }
};

struct UvShader {
    static constexpr int kVaryings = 2;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const { return u.uv_vertex(in); }
    Color pixel(const Fragment& f) const { return Color(f.varyings.v[0], f.varyings.v[1], 0.0f); }
};

}  // namespace glint
