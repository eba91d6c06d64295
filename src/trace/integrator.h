#pragma once

#include <cstdint>

#include "core/ray.h"
#include "film/image.h"
#include "trace/render_context.h"
#include "trace/sample_stream.h"

namespace glint {

// The value of one camera ray: what an integrator of the one pixel loop (camera_ray_passes.h)
// computes. `samples` is the pixel's stream for this pass, after the camera sample's two numbers
// (path draws every number from it); the classic integrators draw theirs from an Rng of stream
// `stream`, an index unique to the pixel and pass. A method that gives each camera ray its value
// names its function in the method table (render/method.cpp); light tracing splats whole passes
// (LightTracingPasses) and mlt moves through paths of its own (mlt_renderer.h).
using CameraRayIntegrator = Color (*)(const RenderContext& context, const Ray& ray,
                                      SampleStream& samples, uint64_t stream);

// World-space shading normal of the first hit; 0 where nothing is hit.
Color integrate_normals(const RenderContext& context, const Ray& ray, SampleStream& samples,
                        uint64_t stream);
// Distance from the eye to the first hit, in scene units; 0 where nothing is hit.
Color integrate_depth(const RenderContext& context, const Ray& ray, SampleStream& samples,
                      uint64_t stream);
// First hit with direct lighting and shadows (whitted.h).
Color integrate_raycast(const RenderContext& context, const Ray& ray, SampleStream& samples,
                        uint64_t stream);
// Recursive: mirror reflection, refraction with Fresnel, shadows (whitted.h).
Color integrate_whitted(const RenderContext& context, const Ray& ray, SampleStream& samples,
                        uint64_t stream);
// Ambient occlusion: from the first hit one ray, cosine-weighted about the normal on the
// viewer's side, 1 when it meets nothing within RenderContext::ao_radius, else 0 (averaged over
// the passes: the unoccluded share of the hemisphere, cosine-weighted); 1 where nothing is hit.
Color integrate_ambient_occlusion(const RenderContext& context, const Ray& ray,
                                  SampleStream& samples, uint64_t stream);
// Monte Carlo path tracing with next-event estimation and MIS (path_tracer.h).
Color integrate_path(const RenderContext& context, const Ray& ray, SampleStream& samples,
                     uint64_t stream);

}  // namespace glint
