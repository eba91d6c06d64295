#include "trace/integrator.h"

#include "core/frame.h"
#include "core/offset.h"
#include "core/rng.h"
#include "shading/sampling.h"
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

Color integrate_ambient_occlusion(const RenderContext& context, const Ray& ray,
                                  SampleStream& samples, uint64_t) {
    Hit hit;
    if (!context.accelerator.intersect(ray, hit)) return Color(1.0f);
    const Vec3 ng = glm::dot(hit.geometric_normal, ray.direction) < 0.0f ? hit.geometric_normal
                                                                         : -hit.geometric_normal;
    const Vec3 n =
        glm::dot(hit.shading_normal, ng) < 0.0f ? -hit.shading_normal : hit.shading_normal;
    const Vec3 wi = Frame::from_z(n).to_world(sample_cosine_hemisphere(samples.next_2d()));
    if (glm::dot(wi, ng) <= 0.0f) return Color(0.0f);  // below the surface itself
    const Ray probe{offset_ray_origin(hit.position, ng, wi), wi, 0.0f, context.ao_radius};
    return Color(context.accelerator.occluded(probe) ? 0.0f : 1.0f);
}

Color integrate_path(const RenderContext& context, const Ray& ray, SampleStream& samples,
                     uint64_t) {
    return trace_path(context, ray, samples, context.settings.next_event);
}

}  // namespace glint
