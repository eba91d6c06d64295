#pragma once

#include "core/ray.h"
#include "core/rng.h"
#include "film/image.h"
#include "trace/render_context.h"

namespace glint {

// The integrators that give each camera ray its value on its own (rendered by
// render_camera_rays); dispatched with a switch, not virtual calls, so the same code can later
// run on a GPU. The path, light and mlt integrators render whole images of their own
// (progressive_renderer.h, mlt_renderer.h).
enum class RayIntegrator {
    kNormals,  // world-space shading normal of the first hit
    kDepth,    // distance from the eye to the first hit, in scene units; 0 where nothing is hit
    kRaycast,  // first hit with direct lighting and shadows
    kWhitted,  // recursive: mirror reflection, refraction with Fresnel, shadows
};

ImageContent integrator_content(RayIntegrator kind);

// The value one camera ray contributes to its pixel.
Color integrate(RayIntegrator kind, const RenderContext& context, const Ray& ray, Rng& rng);

}  // namespace glint
