#pragma once

#include "core/math.h"
#include "scene/material.h"
#include "scene/texture.h"
#include "shading/light_sample.h"
#include "shading/material_texels.h"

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

}  // namespace glint
