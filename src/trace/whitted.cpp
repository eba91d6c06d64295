#include "trace/whitted.h"

#include <algorithm>

#include "core/offset.h"
#include "shading/fresnel.h"
#include "trace/direct_lighting.h"

namespace glint {

namespace {

// The same fog as the rasterizer's, along this ray's segment (DESIGN.md: "fog, once").
Color fogged(const RenderContext& ctx, Color c, const Ray& ray, const Hit* hit, bool from_eye) {
    if (!ctx.fog.enabled()) return c;
    Vec3 direction = glm::normalize(ray.direction);
    if (!hit) return ctx.fog.on_background(c, ray.origin, direction);
    return ctx.fog.on_segment(c, hit->position, ray.origin, direction,
                              hit->t * glm::length(ray.direction), from_eye);
}

}  // namespace

Color trace_raycast(const RenderContext& ctx, const Ray& ray, Rng& rng) {
    Hit hit;
    if (!ctx.accelerator.intersect(ray, hit))
        return fogged(ctx, ctx.environment.radiance(ray.direction), ray, nullptr, true);
    const RayCone cone = ctx.camera_cone.at(hit.t * glm::length(ray.direction));
    return fogged(
        ctx, classic_direct_lighting(ctx, hit, -glm::normalize(ray.direction), 1.0f, cone, rng),
        ray, &hit, true);
}

Color trace_whitted(const RenderContext& ctx, const Ray& ray, int depth, const RayCone& cone,
                    Rng& rng) {
    Hit hit;
    if (!ctx.accelerator.intersect(ray, hit))
        return fogged(ctx, ctx.environment.radiance(ray.direction), ray, nullptr, depth == 0);
    const Material& m = ctx.scene.materials[size_t(hit.material)];
    Vec3 incident = glm::normalize(ray.direction);
    float mirror = m.reflectivity, glass = m.transmission;
    float local_weight = std::max(0.0f, 1.0f - mirror - glass);
    // A ray that reaches a surface from behind crossed the material's inside
    // (KHR_materials_volume).
    auto seen = [&](Color out) {
        if (!hit.front_face) out *= m.volume.transmittance(hit.t * glm::length(ray.direction));
        return fogged(ctx, out, ray, &hit, depth == 0);
    };
    const RayCone cone_at_hit = cone.at(hit.t * glm::length(ray.direction));
    Color out = classic_direct_lighting(ctx, hit, -incident, local_weight, cone_at_hit, rng);
    bool emitter = max_component(m.emission) > 0.0f;
    if (depth >= ctx.settings.max_depth || emitter || (mirror <= 0.0f && glass <= 0.0f))
        return seen(out);

    // Reflect and refract about the shading normal on the side the ray arrives from.
    bool entering = glm::dot(incident, hit.shading_normal) < 0.0f;
    Vec3 n = entering ? hit.shading_normal : -hit.shading_normal;
    auto trace_secondary = [&](Vec3 direction) {
        Ray next{offset_ray_origin(hit.position, hit.geometric_normal, direction), direction, 0.0f,
                 kInfinity};
        return trace_whitted(ctx, next, depth + 1, cone_at_hit, rng);
    };
    Vec3 reflected = reflect_direction(incident, n);
    float reflect_weight = mirror;
    if (glass > 0.0f) {
        float eta = entering ? 1.0f / m.ior : m.ior;
        float fresnel = fresnel_dielectric(-glm::dot(incident, n), eta);
        Vec3 refracted;
        if (fresnel < 1.0f && refract_direction(incident, n, eta, refracted))
            out += (glass * (1.0f - fresnel)) * trace_secondary(refracted);
        else
            fresnel = 1.0f;  // total internal reflection
        reflect_weight += glass * fresnel;
    }
    if (reflect_weight > 0.0f) out += reflect_weight * trace_secondary(reflected);
    return seen(out);
}

}  // namespace glint
