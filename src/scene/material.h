#pragma once

#include <cstdint>
#include <string>

#include "core/math.h"

namespace glint {

// One material carries both the classic fixed-function terms (OpenGL 2.1 / Direct3D 9: ambient,
// diffuse, specular, emission, shininess) used by the rasterizer and the Whitted tracer, and the
// physically based terms (metallic, roughness, transmission, IOR) used by the path tracers.
// Loaders fill `ambient` and `diffuse` from the base colour unless the file gives them.
struct Material {
    std::string name;

    Color base_color{0.8f};              // linear RGB albedo
    int32_t base_color_texture = -1;     // index into Scene::textures; multiplies base_color
    Mat3 base_color_uv_transform{1.0f};  // applied to (u, v, 1); KHR_texture_transform

    Color ambient{0.8f};  // classic ambient reflectance
    Color diffuse{0.8f};  // classic diffuse reflectance
    Color specular{0.0f};
    float shininess = 0.0f;  // Blinn-Phong exponent

    Color emission{0.0f};  // emitted radiance, W·sr⁻¹·m⁻²
    bool two_sided_emission = false;

    float reflectivity = 0.0f;  // weight of the perfect mirror term
    float transmission = 0.0f;  // weight of the refracted term
    float ior = 1.5f;

    float metallic = 0.0f;
    float roughness = 1.0f;
    // glTF's metallicRoughnessTexture (linear): roughness × G, metallic × B.
    int32_t metallic_roughness_texture = -1;
    Mat3 metallic_roughness_uv_transform{1.0f};
    // How the physically based integrators read the material (docs/scene-format.md): the
    // classic terms above (diffuse, specular and shininess, reflectivity, transmission), or
    // glTF's metallic-roughness model (base colour, metallic, roughness, transmission, ior).
    bool metallic_roughness = false;

    bool one_sided = false;  // back faces are invisible (culled) when set
    bool unlit = false;      // KHR_materials_unlit: shows base colour, ignores lights

    // Sets base, ambient and diffuse together, as a file that gives only a colour means.
    void set_base_color(Color c) { base_color = ambient = diffuse = c; }
};

}  // namespace glint
