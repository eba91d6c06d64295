#pragma once

#include "core/rng.h"
#include "trace/render_context.h"

namespace glint {

// The lecture's ray caster: the first hit and its direct lighting with shadows, no recursion.
Color trace_raycast(const RenderContext& context, const Ray& ray, Rng& rng);

// Whitted ray tracing: direct lighting plus perfect mirror reflection (material reflectivity)
// and refraction by Snell's law weighted by exact Fresnel, with total internal reflection, until
// a ray leaves the scene (background), hits an emitter, or `depth` reaches settings.max_depth.
// The local (ambient and diffuse) part is scaled by 1 − reflectivity − transmission, so a mirror
// shows only what it reflects and clear glass only what it reflects and transmits. `cone` is the
// ray's (texture_footprint.h): the camera's for the first, carried through mirrors and glass.
Color trace_whitted(const RenderContext& context, const Ray& ray, int depth, const RayCone& cone,
                    Rng& rng);

}  // namespace glint
