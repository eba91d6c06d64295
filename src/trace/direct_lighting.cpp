#include "trace/direct_lighting.h"

#include <algorithm>

#include "core/offset.h"
#include "shading/classic_shading.h"
#include "shading/direct_reflection.h"

namespace glint {

namespace {

// Radiance reflected towards the eye at p from the area lights (emissive triangles and
// spheres), ∫ f·Le·cosθ dω, estimated with `samples` shadow rays to points chosen by the lights'
// power (stratified in the choice), `brdf(wi)` the reflectance per steradian.
template <typename Brdf>
Color area_lights_term(const RenderContext& ctx, Vec3 p, Vec3 n, Vec3 geometric_normal, int samples,
                       Rng& rng, const Brdf& brdf) {
    const LightSamplerView& lights = ctx.lights.view();
    Color sum(0.0f);
    for (int i = 0; i < samples; ++i) {
        const float u_select = (float(i) + rng.next_float()) / float(samples);
        LightArrival light;
        if (!lights.sample_area_arrival(p, u_select, Vec2(rng.next_float(), rng.next_float()),
                                        light))
            continue;
        const float cos_surface = glm::dot(n, light.wi);
        if (cos_surface <= 0.0f) continue;
        if (ctx.accelerator.occluded(
                shadow_ray_between(p, geometric_normal, light.point, light.light_normal)))
            continue;
        sum += brdf(light.wi) * light.radiance * (cos_surface / light.pdf);
    }
    return sum / float(samples);
}

// Radiance reflected towards the eye at p from the environment map, ∫ f·L·cosθ dω, estimated
// with `samples` directions drawn by the map's importance, each with a shadow ray.
template <typename Brdf>
Color environment_term(const RenderContext& ctx, Vec3 p, Vec3 n, Vec3 geometric_normal, int samples,
                       Rng& rng, const Brdf& brdf) {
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
        sum += brdf(wi) * radiance * (cos_surface / pdf);
    }
    return sum / float(samples);
}

}  // namespace

Color classic_direct_lighting(const RenderContext& ctx, const Hit& hit, Vec3 to_eye,
                              float diffuse_weight, const RayCone& cone, Rng& rng) {
    const Scene& scene = ctx.scene;
    const Material& m = scene.materials[size_t(hit.material)];
    const SurfaceTexels texels = cone_texels(scene, ctx.mipmaps, m, hit, -to_eye, cone);
    const Color texel = texels.base;
    Color emission =
        (hit.front_face || m.two_sided_emission) ? m.emission * texels.emission : Color(0.0f);
    if (m.unlit) return m.base_color * texel + emission;

    // Light the side the viewer is on; a two-sided surface seen from behind shows its back.
    const SurfaceNormals normals =
        surface_normals(hit.shading_normal, hit.tangent, texels).facing(to_eye);
    const Vec3 n = normals.shading;
    Vec3 ng = glm::dot(hit.geometric_normal, to_eye) < 0.0f ? -hit.geometric_normal
                                                            : hit.geometric_normal;
    ClassicSurface surface{m.ambient * texel * diffuse_weight, m.diffuse * texel * diffuse_weight,
                           m.specular, m.shininess};
    Color out = emission + surface.ambient * scene.ambient_light;
    for (const Light& light : scene.lights) {
        LightSample s = sample_light(light, hit.position);
        if (max_component(s.intensity) <= 0.0f && max_component(s.ambient) <= 0.0f) continue;
        Color term = direct_light_term(m, texels, surface, normals, to_eye, s);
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
    // Area lights and the environment map through `light_samples` shadow rays each, reflected
    // by the classic Lambertian term or the metallic-roughness BRDF.
    const int samples = std::max(1, ctx.settings.light_samples);
    const bool environment = ctx.environment.view().has_map();
    const bool area_lights = ctx.lights.view().area_count > 0;
    if (!area_lights && !environment) return out;
    auto add = [&](const auto& brdf) {
        if (area_lights) out += area_lights_term(ctx, hit.position, n, ng, samples, rng, brdf);
        if (environment) out += environment_term(ctx, hit.position, n, ng, samples, rng, brdf);
    };
    if (m.metallic_roughness) {
        const Bsdf bsdf = make_bsdf(m, texels, normals);
        add([&](Vec3 wi) { return bsdf.eval(to_eye, wi); });
    } else if (max_component(surface.diffuse) > 0.0f) {
        const Color lambert = surface.diffuse / kPi;
        add([&](Vec3) { return lambert; });
    }
    return out;
}

}  // namespace glint
