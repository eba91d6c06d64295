#pragma once

#include <cstdint>

#include "core/ray.h"
#include "film/image.h"
#include "trace/render_context.h"
#include "trace/sample_stream.h"

namespace glint {

// The integrators that give each camera ray its value, rendered by the one pixel loop
// (camera_ray_passes.h); dispatched with a switch, not virtual calls, so the same code can later
// run on a GPU. Light tracing splats whole passes (LightTracingPasses) and mlt moves through
// paths of its own (mlt_renderer.h).
enum class RayIntegrator {
    kNormals,  // world-space shading normal of the first hit
    kDepth,    // distance from the eye to the first hit, in scene units; 0 where nothing is hit
    kRaycast,  // first hit with direct lighting and shadows
    kWhitted,  // recursive: mirror reflection, refraction with Fresnel, shadows
    kPath,     // Monte Carlo path tracing with next-event estimation and MIS
};

ImageContent integrator_content(RayIntegrator kind);

// The value of one camera ray. `samples` is the pixel's stream for this pass (path draws every
// number from it); the classic integrators draw theirs from an Rng of stream `stream`, an index
// unique to the pixel and pass.
Color integrate(RayIntegrator kind, const RenderContext& context, const Ray& ray,
                SampleStream& samples, uint64_t stream);

}  // namespace glint
