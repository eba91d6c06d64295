#pragma once

#include "scene/material.h"
#include "shading/classic_shading.h"
#include "shading/light_sample.h"
#include "shading/material_bsdf.h"

namespace glint {

// What a punctual light reflects towards the eye at a point of the classic integrators
// (raster, raycast, whitted), whichever model the material has: the classic Blinn-Phong term,
// or for metallic-roughness materials the glTF BRDF that `path` samples (make_bsdf), lit by the
// light's radiant intensity π·I (DESIGN.md: a Lambertian albedo ρ then reflects ρ·I·cos θ, as the
// classic term does), so that the integrators agree on direct light. `classic` holds the
// material's classic reflectances with the texel applied; the normals face the eye.
GLINT_HD inline Color direct_light_term(const Material& m, const SurfaceTexels& texels,
                                        const ClassicSurface& classic,
                                        const SurfaceNormals& normals, Vec3 to_eye,
                                        const LightSample& light) {
    const Vec3 n = normals.shading;
    if (!m.metallic_roughness) return classic_light_term(classic, n, to_eye, light);
    Color out = classic.ambient * light.ambient;
    const float cos_light = glm::dot(n, light.to_light);
    if (cos_light <= 0.0f || glm::dot(n, to_eye) <= 0.0f) return out;
    const Bsdf bsdf = make_bsdf(m, texels, normals);
    return out + bsdf.eval(to_eye, light.to_light) * light.intensity * (kPi * cos_light);
}

}  // namespace glint
