#include "trace/integrator.h"

#include "core/rng.h"
#include "trace/path_tracer.h"
#include "trace/whitted.h"

namespace glint {

namespace {

// The classic integrators' own random numbers (soft shadows) come from streams above every
// SampleStream's, so they never repeat the camera sample's numbers.
constexpr uint64_t kClassicStreams = 1ull << 63;

}  // namespace

ImageContent integrator_content(RayIntegrator kind) {
    switch (kind) {
        case RayIntegrator::kNormals:
            return ImageContent::kNormal;
        case RayIntegrator::kDepth:
            return ImageContent::kDepth;
        case RayIntegrator::kRaycast:
        case RayIntegrator::kWhitted:
        case RayIntegrator::kPath:
            return ImageContent::kRadiance;
    }
    return ImageContent::kRadiance;
}

Color integrate(RayIntegrator kind, const RenderContext& context, const Ray& ray,
                SampleStream& samples, uint64_t stream) {
    switch (kind) {
        case RayIntegrator::kPath:
            return trace_path(context, ray, samples, context.settings.next_event);
        case RayIntegrator::kRaycast: {
            Rng rng(context.settings.seed, kClassicStreams + stream);
            return trace_raycast(context, ray, rng);
        }
        case RayIntegrator::kWhitted: {
            Rng rng(context.settings.seed, kClassicStreams + stream);
            return trace_whitted(context, ray, 0, rng);
        }
        case RayIntegrator::kNormals:
        case RayIntegrator::kDepth:
            break;
    }
    Hit hit;
    if (!context.accelerator.intersect(ray, hit)) return Color(0.0f);
    if (kind == RayIntegrator::kNormals) return hit.shading_normal;
    return Color(hit.t * glm::length(ray.direction));
}

}  // namespace glint
