#pragma once

#include "raster/area_light_shading.h"
#include "raster/batched_lighting.h"
#include "raster/shader.h"
#include "raster/shadow_maps.h"
#include "scene/scene.h"
#include "shading/classic_shading.h"
#include "shading/direct_reflection.h"
#include "shading/image_based_lighting.h"
#include "shading/mip_texture.h"
#include "shading/sheen.h"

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
    bool untextured = false;  // the material has no texture of any kind (has_textures)
    // Untextured, classic (not metallic-roughness), lit, and no environment map.
    bool plain = false;
    const ShadowMaps* shadows = nullptr;  // the lights' shadows; null: none
    // The emissive triangles as lights (their shadows follow the punctual lights' in `shadows`).
    const std::vector<RasterAreaLight>* area_lights = nullptr;
    // The punctual lights to shade with, indices into scene->lights in increasing order (the
    // others must add nothing where the shader runs); null: all of them.
    const std::vector<uint32_t>* lights = nullptr;

    Vec3 world_position(const VertexInput& in) const { return in.position; }
    Vec3 world_normal(const VertexInput& in) const { return in.normal; }
    Vec4 clip_position(const VertexInput& in) const {
        return clip_from_eye_offset * Vec4(in.position - eye, 1.0f);
    }
    // Every texel of the material at a fragment whose surface varyings start at `first`
    // (write_surface_varyings), each texture filtered trilinearly for the derivatives of its
    // own coordinate set (zero derivatives: the full-resolution level, bilinear).
    SurfaceTexels texels(const Fragment& f, int first) const {
        const SurfaceCoordinates at = read_surface_varyings(f.varyings.v + first);
        if (untextured) {  // what every lookup's fallback gives, without the lookups
            SurfaceTexels t;
            t.base = Color(at.color);
            t.alpha = at.color.w;
            return t;
        }
        return read_surface_texels(*material, at.color, [&](const TextureRef& ref, Vec4 fallback) {
            if (ref.texture < 0) return fallback;
            const int set = ref.uv_set == 1 ? 1 : 0;
            const Mat3& m = ref.uv_transform;
            const Vec3 st = m * Vec3(at.uv[set], 1.0f);
            if (!is_finite(st)) return fallback;
            const float* dx = f.ddx.v + first + 2 * set;
            const float* dy = f.ddy.v + first + 2 * set;
            const Vec2 st_dx(m * Vec3(dx[0], dx[1], 0.0f)), st_dy(m * Vec3(dy[0], dy[1], 0.0f));
            const MipTexture& t = (*mips)[size_t(ref.texture)];
            const Texture& base = t.levels()[0];
            const float lod =
                base.sampler.mipmaps ? mip_lod(st_dx, st_dy, base.width, base.height) : 0.0f;
            return t.sample(Vec2(st), lod);
        });
    }
    bool textured() const {
        const Material& m = *material;
        return m.base_color_map.present() || m.metallic_roughness_map.present() ||
               m.emission_map.present() || m.normal_map.present() || m.occlusion_map.present();
    }
    ClassicSurface surface(Color texel_color) const {
        return {material->ambient * texel_color, material->diffuse * texel_color,
                material->specular, material->shininess};
    }
    // The colour with the material's coverage (coverage() in material_texels.h).
    Vec4 with_coverage(Color c, const SurfaceTexels& t) const {
        return Vec4(c, glint::coverage(*material, t.alpha));
    }
    // Blended surfaces do not hide what is drawn after them.
    bool writes_depth() const { return material->alpha_mode != AlphaMode::kBlend; }
    // Opaque materials cover every fragment (with_coverage gives 1).
    bool always_covers() const { return material->alpha_mode == AlphaMode::kOpaque; }

    // The surface varyings: both uv sets and the vertex colour with its alpha, 8 floats.
    static constexpr int kSurfaceVaryings = 8;
    static void write_surface_varyings(const VertexInput& in, float* v) {
        const float values[kSurfaceVaryings] = {in.uv.x,    in.uv.y,    in.uv1.x,   in.uv1.y,
                                                in.color.x, in.color.y, in.color.z, in.alpha};
        for (int i = 0; i < kSurfaceVaryings; ++i) v[i] = values[i];
    }
    static SurfaceCoordinates read_surface_varyings(const float* v) {
        return {{Vec2(v[0], v[1]), Vec2(v[2], v[3])}, Vec4(v[4], v[5], v[6], v[7])};
    }
    // The vertex function of the shaders whose only varyings are the surface's.
    ClipVertex surface_vertex(const VertexInput& in) const {
        ClipVertex out{clip_position(in), {}};
        write_surface_varyings(in, out.varyings.v);
        return out;
    }
};

// Light from the environment map by image-based lighting: irradiance for the diffuse part and
// the split sum for the glossy one, unshadowed (as the ambient term is). Classic materials: the
// diffuse reflectance, and a glossy lobe of constant colour `specular` and GGX roughness
// (2 / (shininess + 2))^¼ (the α that `path` gives them, α = roughness²). Metallic-roughness
// materials: Schlick's F0 = mix(0.04, base, metallic), the diffuse base (1 − metallic) dimmed
// by what the dielectric coat reflects; sheen adds its albedo E(n·v) times the irradiance and
// dims the base by as much; a clear coat adds its own split sum about its normal and dims what
// is beneath by its reflectance towards the eye and its mean over the hemisphere (0.092 for
// index 1.5), as `path`'s coat dims both directions.
inline Color environment_lighting(const ShaderUniforms& u, Vec3 p, const SurfaceNormals& normals,
                                  const SurfaceTexels& texels) {
    const Material& m = *u.material;
    const ImageBasedLighting& ibl = *u.environment;
    const Vec3 v = glm::normalize(u.eye - p);
    auto reflected = [&](Vec3 n) { return 2.0f * glm::dot(n, v) * n - v; };
    const Vec3 n = normals.shading;
    const float n_dot_v = std::max(1e-4f, glm::dot(n, v));
    const Color e = ibl.irradiance(n) / kPi;
    if (m.metallic_roughness) {
        const Color base = glm::clamp(m.base_color * texels.base, 0.0f, 1.0f);
        const float metal = std::clamp(m.metallic * texels.metallic, 0.0f, 1.0f);
        const float roughness = std::clamp(m.roughness * texels.roughness, 0.0f, 1.0f);
        const Vec2 ab = ibl.specular_albedo(n_dot_v, roughness);
        const float specular = std::clamp(m.specular_layer.factor * texels.specular, 0.0f, 1.0f);
        const Color tint = glm::clamp(m.specular_layer.color * texels.specular_color, 0.0f, 1.0f);
        const Color f0 = glm::mix(Color(0.04f) * specular * tint, base, metal);
        const Color f_scale = glm::mix(Color(specular) * tint, Color(1.0f), metal);
        const float coat = specular * max_component(tint) * (0.04f * ab.x + ab.y);
        Color out =
            ibl.prefiltered_radiance(reflected(n), roughness) * (f0 * ab.x + f_scale * ab.y) +
            base * ((1.0f - metal) * (1.0f - coat)) * e;
        const Color sheen_color = glm::clamp(m.sheen.color * texels.sheen_color, 0.0f, 1.0f);
        if (max_component(sheen_color) > 0.0f) {
            const float sheen_roughness =
                std::clamp(m.sheen.roughness * texels.sheen_roughness, kMinSheenRoughness, 1.0f);
            const float albedo = std::min(1.0f, sheen_albedo(n_dot_v, sheen_roughness));
            out = out * (1.0f - max_component(sheen_color) * albedo) + sheen_color * albedo * e;
        }
        const float clearcoat = std::clamp(m.clearcoat.factor * texels.clearcoat, 0.0f, 1.0f);
        if (clearcoat > 0.0f) {
            const Vec3 nc = normals.coat;
            const float roughness_c =
                std::clamp(m.clearcoat.roughness * texels.clearcoat_roughness, 0.0f, 1.0f);
            const Vec2 abc = ibl.specular_albedo(std::max(1e-4f, glm::dot(nc, v)), roughness_c);
            const float reflectance = clearcoat * (0.04f * abc.x + abc.y);
            out = out * ((1.0f - reflectance) * (1.0f - clearcoat * 0.092f)) +
                  ibl.prefiltered_radiance(reflected(nc), roughness_c) * reflectance;
        }
        return out;
    }
    const Vec3 r = reflected(n);
    Color out = glm::clamp(m.diffuse * texels.base, 0.0f, 1.0f) * e;
    if (m.shininess > 0.0f && max_component(m.specular) > 0.0f) {
        const float roughness = std::pow(2.0f / (m.shininess + 2.0f), 0.25f);
        const Vec2 ab = ibl.specular_albedo(n_dot_v, roughness);
        out += glm::clamp(m.specular, 0.0f, 1.0f) * ibl.prefiltered_radiance(r, roughness) *
               (ab.x + ab.y);
    }
    return out;
}

// The fixed-function lighting equation at one point with unit normal n, without emission, the
// direct light shadowed where the uniforms have shadow maps: global ambient·ambient + Σ
// attenuation·(light ambient·ambient + N·L·diffuse + specular) — for metallic-roughness materials
// the glTF BRDF in place of the last two (direct_light_term) — plus the environment map's light;
// the ambient and environment terms scaled by the occlusion texture. The caller picks the side:
// two-sided materials light back faces with the reversed normal, as OpenGL's two-sided lighting
// model does.
inline Color classic_reflection(const ShaderUniforms& u, Vec3 p, const SurfaceNormals& normals,
                                const SurfaceTexels& t) {
    ClassicSurface s = u.surface(t.base);
    const Vec3 to_eye =
        u.infinite_viewer == Vec3(0.0f) ? glm::normalize(u.eye - p) : u.infinite_viewer;
    Color out = t.occlusion * s.ambient * u.scene->ambient_light;
    auto add_light = [&](size_t i) {
        LightSample sample = sample_light(u.scene->lights[i], p);
        // Past its range (or its cone) a light adds exactly nothing: no shadow lookup for it.
        if (sample.intensity == Color(0.0f) && sample.ambient == Color(0.0f) &&
            sample.specular == Color(0.0f))
            return;
        cast_shadow(u.shadows, i, p, normals.shading, sample);
        sample.ambient *= t.occlusion;
        out += direct_light_term(*u.material, t, s, normals, to_eye, sample);
    };
    if (u.lights)
        for (uint32_t i : *u.lights) add_light(i);
    else
        for (size_t i = 0; i < u.scene->lights.size(); ++i) add_light(i);
    if (u.area_lights && !u.area_lights->empty()) {
        // Lambertian reflection of the area lights' irradiance, as the ray tracers' classic
        // shading has it (no glossy term from area lights); metallic-roughness materials their
        // diffuse base.
        const Material& m = *u.material;
        const Color reflectance = m.metallic_roughness
                                      ? glm::clamp(m.base_color * t.base, 0.0f, 1.0f) *
                                            (1.0f - std::clamp(m.metallic * t.metallic, 0.0f, 1.0f))
                                      : s.diffuse;
        Color irradiance(0.0f);
        const size_t first_shadow = u.scene->lights.size();
        for (size_t k = 0; k < u.area_lights->size(); ++k) {
            const RasterAreaLight& light = (*u.area_lights)[k];
            const Color e = area_light_irradiance(light, p, normals.shading);
            if (max_component(e) <= 0.0f) continue;
            irradiance += u.shadows
                              ? e * u.shadows->visibility(first_shadow + k, p, normals.shading,
                                                          glm::normalize(light.center - p))
                              : e;
        }
        out += reflectance / kPi * irradiance;
    }
    if (u.environment) out += t.occlusion * environment_lighting(u, p, normals, t);
    return out;
}

// Emission (textured) plus the reflection; unlit materials show base colour and emission.
inline Color classic_lighting(const ShaderUniforms& u, Vec3 p, const SurfaceNormals& normals,
                              const SurfaceTexels& t) {
    const Material& m = *u.material;
    const Color emission = m.emission * t.emission;
    if (m.unlit) return m.base_color * t.base + emission;
    return emission + classic_reflection(u, p, normals, t);
}

// Emission and base colour (textures and vertex colour included), no lighting.
struct UnlitShader {
    static constexpr int kVaryings = ShaderUniforms::kSurfaceVaryings;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const { return u.surface_vertex(in); }
    bool uses_derivatives() const { return u.textured(); }
    bool writes_depth() const { return u.writes_depth(); }
    bool always_covers() const { return u.always_covers(); }
    Vec4 pixel(const Fragment& f) const {
        const SurfaceTexels t = u.texels(f, 0);
        return u.with_coverage(u.material->base_color * t.base + u.material->emission * t.emission,
                               t);
    }
    // Untextured: the base colour times the vertex colour, plus the emission.
    bool shades_batches() const { return u.untextured; }
    uint32_t batch_varyings() const { return varying_bits(4, 3); }
    void pixels(const FragmentBatch& f, ColorBatch& out) const {
        const Color3 base(u.material->base_color), emission(u.material->emission);
        for (int i = 0; i < kBatch; ++i) {
            out.r[i] = base.c[0] * f.v[4][i] + emission.c[0];
            out.g[i] = base.c[1] * f.v[5][i] + emission.c[1];
            out.b[i] = base.c[2] * f.v[6][i] + emission.c[2];
        }
    }
};

// Emission plus the global ambient term only.
struct AmbientShader {
    static constexpr int kVaryings = ShaderUniforms::kSurfaceVaryings;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const { return u.surface_vertex(in); }
    bool uses_derivatives() const { return u.textured(); }
    bool writes_depth() const { return u.writes_depth(); }
    bool always_covers() const { return u.always_covers(); }
    Vec4 pixel(const Fragment& f) const {
        const SurfaceTexels t = u.texels(f, 0);
        return u.with_coverage(u.material->emission * t.emission +
                                   t.occlusion * u.surface(t.base).ambient * u.scene->ambient_light,
                               t);
    }
};

// Lighting per vertex, as the lecture's vertex shader and OpenGL 2.1's fixed function do it:
// the colour is clamped to [0, 1] at each vertex and interpolated perspective-correctly, and the
// texture modulates it per pixel (GL_MODULATE: sampled at every fragment, not at the vertices,
// so a texture on a few large triangles is not lost). Like GL's two-sided lighting, a two-sided
// material gets a second colour per vertex for the reversed normal, which back faces show.
struct GouraudShader {
    static constexpr int kVaryings = 6 + ShaderUniforms::kSurfaceVaryings;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 p = u.world_position(in), n = u.world_normal(in);
        // As in GL, emission is part of the clamped vertex colour (and modulated by the
        // texture with the rest); an emission texture instead adds its emission per pixel.
        const bool emission_per_pixel = u.material->emission_map.present();
        auto lit = [&](Vec3 normal) {
            Color c = classic_reflection(u, p, {normal, normal}, SurfaceTexels{});
            if (!emission_per_pixel) c += u.material->emission;
            return glm::clamp(c, 0.0f, 1.0f);
        };
        Color front = lit(n), back = u.material->one_sided ? Color(0.0f) : lit(-n);
        ClipVertex out{u.clip_position(in), {{front.x, front.y, front.z, back.x, back.y, back.z}}};
        u.write_surface_varyings(in, out.varyings.v + 6);
        return out;
    }
    bool uses_derivatives() const { return u.textured(); }
    bool writes_depth() const { return u.writes_depth(); }
    bool always_covers() const { return u.always_covers(); }
    Vec4 pixel(const Fragment& f) const {
        const float* c = f.varyings.v + (f.front_facing ? 0 : 3);
        const SurfaceTexels t = u.texels(f, 6);
        Color lit = Color(c[0], c[1], c[2]) * t.base;
        if (u.material->emission_map.present()) lit += u.material->emission * t.emission;
        return u.with_coverage(lit, t);
    }
    // Untextured: the side's colour times the vertex colour.
    bool shades_batches() const { return u.untextured; }
    uint32_t batch_varyings() const { return varying_bits(0, 6) | varying_bits(10, 3); }
    void pixels(const FragmentBatch& f, ColorBatch& out) const {
        const int side = f.front_facing ? 0 : 3;
        for (int i = 0; i < kBatch; ++i) {
            out.r[i] = f.v[side][i] * f.v[10][i];
            out.g[i] = f.v[side + 1][i] * f.v[11][i];
            out.b[i] = f.v[side + 2][i] * f.v[12][i];
        }
    }
};

// The same equation per pixel, from interpolated world position, normal, tangent and surface
// varyings; every texture filtered trilinearly with its coordinates' derivatives, the normal
// map applied in the interpolated tangent frame.
struct PhongShader {
    static constexpr int kVaryings = 10 + ShaderUniforms::kSurfaceVaryings;
    ShaderUniforms u;
    ClipVertex vertex(const VertexInput& in) const {
        Vec3 p = u.world_position(in), n = u.world_normal(in);
        const Vec4& t = in.tangent;
        ClipVertex out{u.clip_position(in), {{p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, t.z, t.w}}};
        u.write_surface_varyings(in, out.varyings.v + 10);
        return out;
    }
    bool uses_derivatives() const { return u.textured(); }
    bool writes_depth() const { return u.writes_depth(); }
    bool always_covers() const { return u.always_covers(); }
    Vec4 pixel(const Fragment& f) const {
        const Varyings& v = f.varyings;
        Vec3 n(v.v[3], v.v[4], v.v[5]);
        float len = glm::length(n);
        if (len > 0.0f) n /= len;
        if (u.plain) return plain_lighting(f, n);
        const SurfaceTexels t = u.texels(f, 10);
        const Vec4 tangent(v.v[6], v.v[7], v.v[8], v.v[9] < 0.0f ? -1.0f : 1.0f);
        const SurfaceNormals normals = surface_normals(n, tangent, t);
        return u.with_coverage(classic_lighting(u, Vec3(v.v[0], v.v[1], v.v[2]),
                                                f.front_facing ? normals : normals.flipped(), t),
                               t);
    }

    bool shades_batches() const { return u.plain; }
    // Position, normal and the vertex colour (not its alpha: the batches are opaque).
    uint32_t batch_varyings() const { return varying_bits(0, 6) | varying_bits(14, 3); }
    void pixels(const FragmentBatch& f, ColorBatch& out) const {
        plain_lighting_batch(*u.material, *u.scene, u.shadows, u.eye, u.infinite_viewer, f, 0, 3,
                             14, out);
    }

  private:
    // classic_lighting for a plain material (ShaderUniforms::plain), whose texels are all the
    // defaults but the vertex colour: the same arithmetic without the texel set, the normal map
    // and the branches for what the material does not have.
    Vec4 plain_lighting(const Fragment& f, Vec3 n) const {
        const float* v = f.varyings.v;
        const Vec3 p(v[0], v[1], v[2]);
        const Vec4 vertex_color(v[14], v[15], v[16], v[17]);
        const ClassicSurface s = u.surface(Color(vertex_color));
        const Vec3 normal = f.front_facing ? n : -n;
        const Vec3 to_eye =
            u.infinite_viewer == Vec3(0.0f) ? glm::normalize(u.eye - p) : u.infinite_viewer;
        Color out = s.ambient * u.scene->ambient_light;
        for (size_t i = 0; i < u.scene->lights.size(); ++i) {
            LightSample sample = sample_light(u.scene->lights[i], p);
            cast_shadow(u.shadows, i, p, normal, sample);
            out += classic_light_term(s, normal, to_eye, sample);
        }
        return Vec4(u.material->emission + out, coverage(*u.material, vertex_color.w));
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
    ClipVertex vertex(const VertexInput& in) const {
        return {u.clip_position(in), {{in.uv.x, in.uv.y}}};
    }
    Color pixel(const Fragment& f) const { return Color(f.varyings.v[0], f.varyings.v[1], 0.0f); }
};

}  // namespace glint
