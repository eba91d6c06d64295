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

Color integrate_normals(const RenderContext& context, const Ray& ray, SampleStream&, uint64_t) {
    Hit hit;
    return context.accelerator.intersect(ray, hit) ? hit.shading_normal : Color(0.0f);
}

Color integrate_depth(const RenderContext& context, const Ray& ray, SampleStream&, uint64_t) {
    Hit hit;
    if (!context.accelerator.intersect(ray, hit)) return Color(0.0f);
    return Color(hit.t * glm::length(ray.direction));
}

Color integrate_raycast(const RenderContext& context, const Ray& ray, SampleStream&,
                        uint64_t stream) {
    Rng rng(context.settings.seed, kClassicStreams + stream);
    return trace_raycast(context, ray, rng);
}

Color integrate_whitted(const RenderContext& context, const Ray& ray, SampleStream&,
                        uint64_t stream) {
    Rng rng(context.settings.seed, kClassicStreams + stream);
    return trace_whitted(context, ray, 0, context.camera_cone, rng);
}

Color integrate_path(const RenderContext& context, const Ray& ray, SampleStream& samples,
                     uint64_t) {
    return trace_path(context, ray, samples, context.settings.next_event);
}

}  // namespace glint
