#include "trace/direct_lighting.h"

#include <algorithm>

#include "core/offset.h"
#include "shading/classic_shading.h"

namespace glint {

namespace {

// Radiance reflected by a Lambertian reflectance `diffuse` at p from one emissive triangle:
// (diffuse/π)·∫ Le·cosθ·cosθ'/r² dA, estimated with n×n stratified samples, each with a shadow ray.
Color area_light_term(const RenderContext& ctx, const EmissiveTriangle& light, Vec3 p, Vec3 n,
                      Vec3 geometric_normal, Color diffuse, int strata, Rng& rng) {
    Color sum(0.0f);
    for (int i = 0; i < strata; ++i)
        for (int j = 0; j < strata; ++j) {
            float u = (float(i) + rng.next_float()) / float(strata),
                  v = (float(j) + rng.next_float()) / float(strata);
            Vec3 q = triangle_point(light, u, v);
            Vec3 d = q - p;
            float r2 = glm::dot(d, d);
            if (!(r2 > 0.0f)) continue;
            Vec3 w = d / std::sqrt(r2);
            float cos_surface = glm::dot(n, w);
            float cos_light = -glm::dot(light.normal, w);
            if (light.two_sided) cos_light = std::fabs(cos_light);
            if (cos_surface <= 0.0f || cos_light <= 0.0f) continue;
            if (ctx.accelerator.occluded(shadow_ray_between(p, geometric_normal, q, light.normal)))
                continue;
            sum +=
                emitted_radiance(light, ctx.scene.textures, u, v) * (cos_surface * cos_light / r2);
        }
    return diffuse * sum * (light.area / (kPi * float(strata * strata)));
}

// Radiance reflected by a Lambertian reflectance `diffuse` at p from the environment map,
// (diffuse/π)·∫ L·cosθ dω, estimated with `samples` directions drawn by the map's importance,
// each with a shadow ray.
Color environment_term(const RenderContext& ctx, Vec3 p, Vec3 n, Vec3 geometric_normal,
                       Color diffuse, int samples, Rng& rng) {
    const EnvironmentView& env = ctx.environment.view();
    Color sum(0.0f);
    for (int i = 0; i < samples; ++i) {
        Vec3 wi;
        Color radiance;
        float pdf;
        if (!env.sample(Vec2(rng.next_float(), rng.next_float()), wi, radiance, pdf)) continue;
        float cos_surface = glm::dot(n, wi);
        if (cos_surface <= 0.0f || glm::dot(geometric_normal, wi) <= 0.0f) continue;
        Ray shadow{offset_ray_origin(p, geometric_normal, wi), wi, 0.0f, kInfinity};
        if (ctx.accelerator.occluded(shadow)) continue;
        sum += radiance * (cos_surface / pdf);
    }
    return diffuse * sum / (kPi * float(samples));
}

}  // namespace

Color classic_direct_lighting(const RenderContext& ctx, const Hit& hit, Vec3 to_eye,
                              float diffuse_weight, Rng& rng) {
    const Scene& scene = ctx.scene;
    const Material& m = scene.materials[size_t(hit.material)];
    const SurfaceTexels texels = surface_texels(m, scene.textures, hit.surface);
    const Color texel = texels.base;
    Color emission =
        (hit.front_face || m.two_sided_emission) ? m.emission * texels.emission : Color(0.0f);
    if (m.unlit) return m.base_color * texel + emission;

    // Light the side the viewer is on; a two-sided surface seen from behind shows its back.
    const Vec3 mapped = perturbed_normal(hit.shading_normal, hit.tangent, texels.normal);
    Vec3 n = glm::dot(mapped, to_eye) < 0.0f ? -mapped : mapped;
    Vec3 ng = glm::dot(hit.geometric_normal, to_eye) < 0.0f ? -hit.geometric_normal
                                                            : hit.geometric_normal;
    ClassicSurface surface{m.ambient * texel * diffuse_weight, m.diffuse * texel * diffuse_weight,
                           m.specular, m.shininess};
    Color out = emission + surface.ambient * scene.ambient_light;
    for (const Light& light : scene.lights) {
        LightSample s = sample_light(light, hit.position);
        if (max_component(s.intensity) <= 0.0f && max_component(s.ambient) <= 0.0f) continue;
        Color term = classic_light_term(surface, n, to_eye, s);
        if (glm::dot(n, s.to_light) > 0.0f) {
            Vec3 origin = offset_ray_origin(hit.position, ng, s.to_light);
            float reach = light.type == LightType::kDirectional
                              ? kInfinity
                              : glm::length(light.position - origin);
            if (ctx.accelerator.occluded(Ray{origin, s.to_light, 0.0f, reach}))
                term = surface.ambient * s.ambient;  // in shadow: the light's ambient part only
        }
        out += term;
    }
    if (max_component(surface.diffuse) > 0.0f) {
        int strata = std::max(1, int(std::lround(std::sqrt(float(ctx.settings.light_samples)))));
        for (const EmissiveTriangle& light : ctx.emitters)
            out += area_light_term(ctx, light, hit.position, n, ng, surface.diffuse, strata, rng);
        if (ctx.environment.view().has_map())
            out += environment_term(ctx, hit.position, n, ng, surface.diffuse,
                                    std::max(1, ctx.settings.light_samples), rng);
    }
    return out;
}

}  // namespace glint
