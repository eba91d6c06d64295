#include "trace/light_tracer.h"

#include "core/offset.h"
#include "core/rng.h"
#include "shading/classic_shading.h"
#include "shading/light_sample.h"
#include "shading/material_bsdf.h"
#include "shading/sampling.h"

namespace glint {

LightTracer::LightTracer(const RenderContext& context) : ctx_(context) {
    const Scene& scene = context.scene;
    const float aspect = float(context.settings.width) / float(context.settings.height);
    Mat4 clip_from_view = scene.camera.clip_from_view(aspect);
    view_from_world_ = scene.camera.view_from_world();
    clip_from_world_ = clip_from_view * view_from_world_;
    // The image plane at view z = −1 spans x in ±1/P00 and y in ±1/P11.
    film_area_ = 4.0f / (clip_from_view[0][0] * clip_from_view[1][1]);
    eye_ = scene.camera.eye();
}

template <typename F>
void LightTracer::connect_to_camera(Vec3 x, Vec3 ng, const Splat& splat,
                                    F&& radiance_to_eye) const {
    Film& film = splat.film;
    Vec4 clip = clip_from_world_ * Vec4(x, 1.0f);
    if (!(clip.w > 0.0f)) return;
    float px = (clip.x / clip.w * 0.5f + 0.5f) * float(film.width());
    float py = (0.5f - clip.y / clip.w * 0.5f) * float(film.height());
    if (!(px >= 0.0f && py >= 0.0f && px < float(film.width()) && py < float(film.height())))
        return;
    Vec3 to_eye = eye_ - x;
    float distance = glm::length(to_eye);
    if (!(distance > 0.0f)) return;
    to_eye /= distance;
    Color radiance = radiance_to_eye(to_eye);
    if (max_component(radiance) <= 0.0f) return;
    Vec3 from = offset_ray_origin(x, ng, to_eye);
    if (ctx_.accelerator.occluded(Ray{from, eye_ - from, 0.0f, 1.0f})) return;
    // The pinhole's importance W = 1 / (A·cos⁴θ) times the camera end of the geometry term,
    // cosθ / d²: a vertex's splat is its radiance towards the eye times 1 / (A·cos³θ·d²).
    Vec3 view = Vec3(view_from_world_ * Vec4(x, 1.0f));
    float cos_theta = -view.z / glm::length(view);
    float importance =
        1.0f / (film_area_ * cos_theta * cos_theta * cos_theta * distance * distance);
    Color value = radiance * importance;
    if (!is_finite(value)) return;
    film.add_splat(splat.lane, Vec2(px, py), value);
}

void LightTracer::trace_one(uint64_t path, uint64_t seed, const Splat& splat) const {
    const Scene& scene = ctx_.scene;
    const int max_depth = ctx_.settings.max_depth;
    Rng rng(seed, path);
    LightEmission e;
    float u_select = rng.next_float();
    Vec2 u_position(rng.next_float(), rng.next_float()),
        u_direction(rng.next_float(), rng.next_float());
    if (!ctx_.lights.sample_emission(u_select, u_position, u_direction, e)) return;
    if (e.area_pdf > 0.0f)  // the emitter seen directly
        connect_to_camera(e.origin, e.normal, splat, [&](Vec3 to_eye) {
            float cos_light = glm::dot(e.normal, to_eye);
            return cos_light > 0.0f ? e.area_radiance * (cos_light / e.area_pdf) : Color(0.0f);
        });
    Color throughput = e.weight;
    Ray ray{e.origin, e.direction, 0.0f, kInfinity};
    if (e.area_pdf > 0.0f) ray.origin = offset_ray_origin(e.origin, e.normal, e.direction);
    for (int depth = 1; depth <= max_depth; ++depth) {
        Hit hit;
        if (!ctx_.accelerator.intersect(ray, hit)) return;
        if (depth == 1 && e.punctual) {
            // The classic attenuation in place of the inverse square law the ray density has.
            float d = hit.t;
            if (e.punctual->range > 0.0f && d > e.punctual->range) return;
            throughput *= d * d * light_attenuation(e.punctual->attenuation, d);
        }
        const Material& m = scene.materials[size_t(hit.material)];
        if (!hit.front_face) throughput *= m.volume.transmittance(hit.t);  // crossed its inside
        // KHR_materials_unlit: neither lit nor reflecting (as in `path`); the camera pass shows it.
        if (m.unlit) return;
        const SurfaceTexels texels = surface_texels(m, scene.textures, hit.surface);
        Bsdf bsdf = make_bsdf(m, texels, surface_normals(hit.shading_normal, hit.tangent, texels));
        if (bsdf.empty()) return;
        const Vec3 to_light = -ray.direction;
        if (bsdf.has_non_delta())
            connect_to_camera(hit.position, hit.geometric_normal, splat, [&](Vec3 to_eye) {
                return throughput * bsdf.eval(to_light, to_eye, TransportMode::kImportance) *
                       std::fabs(glm::dot(to_eye, bsdf.frame.z));
            });
        if (depth == max_depth) return;
        BsdfSample s;
        float uc = rng.next_float();
        Vec2 u(rng.next_float(), rng.next_float());
        if (!bsdf.sample(to_light, uc, u, s, TransportMode::kImportance)) return;
        throughput *= s.f * (std::fabs(glm::dot(s.wi, bsdf.frame.z)) / s.pdf);
        if (!is_finite(throughput) || max_component(throughput) <= 0.0f) return;
        ray =
            Ray{offset_ray_origin(hit.position, hit.geometric_normal, s.wi), s.wi, 0.0f, kInfinity};
        if (depth >= kRouletteStartDepth && !survives_roulette(throughput, rng.next_float()))
            return;
    }
}

void LightTracer::trace(uint64_t first, uint64_t count, uint64_t seed, Film& film, int lane) const {
    const Splat splat{film, lane};
    for (uint64_t i = first; i < first + count; ++i) trace_one(i, seed, splat);
}

}  // namespace glint
