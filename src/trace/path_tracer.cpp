#include "trace/path_tracer.h"

#include "core/offset.h"
#include "shading/classic_shading.h"
#include "shading/material_bsdf.h"
#include "shading/sampling.h"
#include "trace/mlt_sampler.h"
#include "trace/sample_stream.h"

namespace glint {

namespace {

// Direct light at a surface point from one light chosen by power, through an unoccluded shadow
// ray, MIS-weighted against the BSDF's own sampling of the same direction.
template <typename Samples>
Color next_event(const RenderContext& ctx, const Bsdf& bsdf, const Hit& hit, Vec3 wo,
                 Samples& samples) {
    LightArrival light;
    float u_select = samples.next_1d();
    Vec2 u = samples.next_2d();
    if (!ctx.lights.sample_arrival(hit.position, u_select, u, light)) return Color(0.0f);
    Color f = bsdf.eval(wo, light.wi);
    float cos_surface = std::fabs(glm::dot(light.wi, bsdf.frame.z));
    if (max_component(f) <= 0.0f || cos_surface <= 0.0f) return Color(0.0f);
    Vec3 from = offset_ray_origin(hit.position, hit.geometric_normal, light.wi);
    Ray shadow{from, light.wi, 0.0f, kInfinity};
    if (light.area) {
        shadow =
            shadow_ray_between(hit.position, hit.geometric_normal, light.point, light.light_normal);
    } else if (std::isfinite(light.distance)) {
        shadow.t_max = glm::length(hit.position + light.distance * light.wi - from);
    }
    if (ctx.accelerator.occluded(shadow)) return Color(0.0f);
    float weight = light.delta ? 1.0f : power_heuristic(light.pdf, bsdf.pdf(wo, light.wi));
    return f * light.radiance * (cos_surface * weight / light.pdf);
}

// The light sampler's density for the emitter a BSDF-sampled ray hit (zero where the emitter is
// not one it samples: infinite planes).
float emitter_pdf(const RenderContext& ctx, const Hit& hit, const Material& m, Vec3 from) {
    const Instance& inst = ctx.scene.instances[hit.instance];
    float distance = glm::length(hit.position - from);
    Vec3 w = (hit.position - from) / distance;
    const float cos_light = std::fabs(glm::dot(hit.geometric_normal, w));
    if (inst.kind == ShapeKind::kSphere)
        return ctx.lights.view().sphere_pdf(hit.instance, hit.position, from, cos_light);
    if (inst.kind == ShapeKind::kPlane) return 0.0f;  // infinite: seen, never sampled
    return ctx.lights.area_pdf(m.emission, m.two_sided_emission, distance, cos_light);
}

}  // namespace

template <typename Samples>
Color trace_path(const RenderContext& ctx, const Ray& camera_ray, Samples& samples,
                 bool next_event_on) {
    const Scene& scene = ctx.scene;
    const int max_depth = ctx.settings.max_depth;
    Ray ray{camera_ray.origin, glm::normalize(camera_ray.direction), 0.0f, kInfinity};
    Color radiance(0.0f), throughput(1.0f);
    bool delta_bounce = true;  // the camera ray counts as one: nothing to weigh against
    float bsdf_pdf = 0.0f;
    RayCone cone = ctx.camera_cone;  // through the camera and delta bounces only
    for (int depth = 0;; ++depth) {
        Hit hit;
        if (!ctx.accelerator.intersect(ray, hit)) {
            float weight =
                delta_bounce || !next_event_on
                    ? 1.0f
                    : power_heuristic(bsdf_pdf, ctx.lights.environment_pdf(ray.direction));
            radiance += throughput * ctx.environment.radiance(ray.direction) * weight;
            break;
        }
        const Material& m = scene.materials[size_t(hit.material)];
        if (!hit.front_face) throughput *= m.volume.transmittance(hit.t);  // crossed its inside
        cone = cone.at(hit.t);
        const SurfaceTexels texels = cone_texels(scene, ctx.mipmaps, m, hit, ray.direction, cone);
        if (m.unlit) {  // KHR_materials_unlit: the base colour, as if emitted, and nothing else
            radiance += throughput * m.base_color * texels.base;
            break;
        }
        if ((hit.front_face || m.two_sided_emission) && max_component(m.emission) > 0.0f) {
            float weight = delta_bounce || !next_event_on
                               ? 1.0f
                               : power_heuristic(bsdf_pdf, emitter_pdf(ctx, hit, m, ray.origin));
            radiance += throughput * m.emission * texels.emission * weight;
        }
        if (depth == max_depth) break;
        Bsdf bsdf = make_bsdf(m, texels, surface_normals(hit.shading_normal, hit.tangent, texels));
        if (bsdf.empty()) break;
        const Vec3 wo = -ray.direction;
        if (next_event_on && bsdf.has_non_delta())
            radiance += throughput * next_event(ctx, bsdf, hit, wo, samples);
        BsdfSample s;
        float uc = samples.next_1d();
        Vec2 u = samples.next_2d();
        if (!bsdf.sample(wo, uc, u, s)) break;
        throughput *= s.f * (std::fabs(glm::dot(s.wi, bsdf.frame.z)) / s.pdf);
        if (!is_finite(throughput) || max_component(throughput) <= 0.0f) break;
        delta_bounce = s.delta;
        bsdf_pdf = s.pdf;
        if (!s.delta) cone = RayCone{};
        ray =
            Ray{offset_ray_origin(hit.position, hit.geometric_normal, s.wi), s.wi, 0.0f, kInfinity};
        if (depth >= kRouletteStartDepth && !survives_roulette(throughput, samples.next_1d()))
            break;
    }
    return is_finite(radiance) ? radiance : Color(0.0f);
}

template Color trace_path(const RenderContext&, const Ray&, SampleStream&, bool);
template Color trace_path(const RenderContext&, const Ray&, MltSampler&, bool);
template Color trace_path(const RenderContext&, const Ray&, RecordedSamples<SampleStream>&, bool);

}  // namespace glint
