#pragma once

#include "accel/hit.h"
#include "core/rng.h"
#include "trace/render_context.h"

namespace glint {

// The classic local shading of a hit seen from direction `to_eye` (unit, towards the viewer):
// emission, ambient, every punctual light with a hard shadow ray, the emissive triangles through
// context.settings.light_samples shadow rays to points chosen by power (soft shadows), and the
// environment map, if any, with as many shadow rays drawn by its importance. Metallic-roughness
// materials reflect by the glTF BRDF that `path` uses, classic ones by their classic terms.
// `diffuse_weight` scales the ambient and diffuse terms (a mirror or glass keeps only what it does
// not reflect or transmit). Textures are filtered for `cone`, the viewing ray's at the hit.
Color classic_direct_lighting(const RenderContext& context, const Hit& hit, Vec3 to_eye,
                              float diffuse_weight, const RayCone& cone, Rng& rng);

}  // namespace glint
