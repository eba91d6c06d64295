#pragma once

#include "accel/hit.h"
#include "core/rng.h"
#include "trace/render_context.h"

namespace glint {

// The classic local shading of a hit seen from direction `to_eye` (unit, towards the viewer):
// emission, ambient, every punctual light with a hard shadow ray, and every emissive triangle
// with context.settings.light_samples stratified shadow rays (soft shadows), and the environment
// map, if any, with as many shadow rays drawn by its importance. `diffuse_weight`
// scales the ambient and diffuse terms (a mirror or glass keeps only what it does not reflect or
// transmit).
Color classic_direct_lighting(const RenderContext& context, const Hit& hit, Vec3 to_eye,
                              float diffuse_weight, Rng& rng);

}  // namespace glint
