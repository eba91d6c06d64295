#pragma once

#include "core/math.h"
#include "scene/material.h"
#include "scene/texture.h"
#include "shading/light_sample.h"

namespace glint {

// The classic (OpenGL 2.1 / Direct3D 9 fixed-function, and the lecture's) reflection model,
// shared by the ray tracer and the rasterizer:
//   colour = emission + ambient·(global ambient + Σ light ambient)
//          + diffuse·Σ I·max(0, N·L) + specular·Σ (N·H)^shininess   (Blinn-Phong)
// with every light term attenuated. `ambient` and `diffuse` here are the material's reflectances
// already multiplied by its base-colour texture.
struct ClassicSurface {
    Color ambient;
    Color diffuse;
    Color specular;
    float shininess;
};

GLINT_HD inline Color classic_light_term(const ClassicSurface& s, Vec3 n, Vec3 to_eye,
                                         const LightSample& light) {
    float n_dot_l = glm::dot(n, light.to_light);
    Color out = s.ambient * light.ambient;
    if (n_dot_l <= 0.0f) return out;
    out += s.diffuse * light.intensity * n_dot_l;
    if (s.shininess > 0.0f && max_component(s.specular) > 0.0f) {
        Vec3 h = glm::normalize(light.to_light + to_eye);
        out += s.specular * light.specular * std::pow(std::max(0.0f, glm::dot(n, h)), s.shininess);
    }
    return out;
}

// Bilinear lookup with repeat wrapping; uv in glTF's convention (v = 0 at the top row).
// `Tex` is a Texture or a TextureView (anything with width, height and texel(x, y)).
template <typename Tex>
GLINT_HD Vec4 sample_texture(const Tex& t, Vec2 uv) {
    float x = uv.x * float(t.width) - 0.5f, y = uv.y * float(t.height) - 0.5f;
    float fx = std::floor(x), fy = std::floor(y);
    float ax = x - fx, ay = y - fy;
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    int x0 = wrap(int(fx), t.width), x1 = wrap(int(fx) + 1, t.width);
    int y0 = wrap(int(fy), t.height), y1 = wrap(int(fy) + 1, t.height);
    return (1 - ay) * ((1 - ax) * t.texel(x0, y0) + ax * t.texel(x1, y0)) +
           ay * ((1 - ax) * t.texel(x0, y1) + ax * t.texel(x1, y1));
}

// What a material's textures say at a surface point: the base colour's multiplier, and the
// factors metallic and roughness are scaled by (1 without a texture).
struct SurfaceTexels {
    Color base{1.0f};
    float roughness = 1.0f, metallic = 1.0f;
};

// The base-colour multiplier at a surface point: the texture's texel, or white without one.
// `Textures` indexes to textures: the scene's vector, or an array of TextureView on a GPU.
template <typename Textures>
GLINT_HD Color base_color_texel(const Material& m, const Textures& textures, Vec2 uv) {
    if (m.base_color_texture < 0) return Color(1.0f);
    Vec3 t = m.base_color_uv_transform * Vec3(uv, 1.0f);
    if (!is_finite(t)) return Color(1.0f);
    return Color(sample_texture(textures[size_t(m.base_color_texture)], Vec2(t)));
}

template <typename Textures>
GLINT_HD SurfaceTexels surface_texels(const Material& m, const Textures& textures, Vec2 uv) {
    SurfaceTexels out;
    out.base = base_color_texel(m, textures, uv);
    if (m.metallic_roughness_texture >= 0) {
        Vec3 t = m.metallic_roughness_uv_transform * Vec3(uv, 1.0f);
        if (is_finite(t)) {
            Vec4 s = sample_texture(textures[size_t(m.metallic_roughness_texture)], Vec2(t));
            out.roughness = s.y;
            out.metallic = s.z;
        }
    }
    return out;
}

}  // namespace glint
