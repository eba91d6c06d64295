#include "trace/integrator.h"

#include "trace/whitted.h"

namespace glint {

ImageContent integrator_content(RayIntegrator kind) {
    switch (kind) {
        case RayIntegrator::kNormals:
            return ImageContent::kNormal;
        case RayIntegrator::kDepth:
            return ImageContent::kDepth;
        case RayIntegrator::kRaycast:
        case RayIntegrator::kWhitted:
            return ImageContent::kRadiance;
    }
    return ImageContent::kRadiance;
}

Color integrate(RayIntegrator kind, const RenderContext& context, const Ray& ray, Rng& rng) {
    switch (kind) {
        case RayIntegrator::kRaycast:
            return trace_raycast(context, ray, rng);
        case RayIntegrator::kWhitted:
            return trace_whitted(context, ray, 0, rng);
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
