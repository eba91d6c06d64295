#pragma once

#include "scene/material.h"
#include "shading/bsdf.h"

namespace glint {

// The physically based reading of a material at a surface point (docs/scene-format.md, "How
// `path` and `light` shade"), with `texel` the base-colour texture's value there and `normal`
// the unit shading normal on the front side.
//
// Classic materials: the share not given to reflectivity r and transmission t, d = 1 − r − t,
// is Lambertian with reflectance d·diffuse plus a GGX lobe of constant colour d·specular and
// width α = √(2 / (shininess + 2)) (Walter et al.'s Blinn-Phong match); r is a perfect mirror,
// t smooth glass of index ior. Where diffuse + specular exceeds 1 both are scaled down, so the
// material never creates energy.
//
// Metallic-roughness materials (glTF): α = roughness²; a share `metallic` is a GGX conductor
// with Schlick's Fresnel from F0 = base colour; of the rest, a share `transmission` is rough
// glass of index ior tinted by the base colour, and the remainder a Lambertian base under a
// GGX dielectric coat of index ior (the base weighted by (1 − F(θo))(1 − F(θi)): reciprocal and
// energy-conserving).
Bsdf make_bsdf(const Material& material, Color texel, Vec3 normal);

}  // namespace glint
