#include "trace/aov_renderer.h"

#include "core/offset.h"
#include "core/parallel.h"
#include "shading/fresnel.h"
#include "shading/material_texels.h"
#include "trace/camera_rays.h"
#include "trace/sample_stream.h"

namespace glint {

namespace {

// A perfect mirror or clear glass passes the ray on; a denoiser wants what is seen in it.
constexpr int kMaxSpecularBounces = 8;

struct SurfaceSample {
    Color albedo{0.0f};
    Vec3 normal{0.0f};
    float depth = 0.0f;
    Vec3 position{0.0f};
    float object = -1.0f, material = -1.0f;
};

bool is_specular(const Material& m, const SurfaceTexels& texels) {
    if (m.metallic_roughness)
        return m.roughness * texels.roughness == 0.0f &&
               (m.metallic * texels.metallic >= 1.0f ||
                m.transmission * texels.transmission >= 1.0f);
    return m.reflectivity >= 1.0f || m.transmission >= 1.0f;
}

// What the AOVs read: the scene and rays into it, none of a render's lights or mipmaps.
struct AovContext {
    const Scene& scene;
    const Accelerator& accelerator;
};

SurfaceSample trace_surface(const AovContext& ctx, Ray ray) {
    SurfaceSample out;
    Hit hit;
    for (int bounce = 0; bounce <= kMaxSpecularBounces; ++bounce) {
        if (!ctx.accelerator.intersect(ray, hit)) return out;
        const Material& m = ctx.scene.materials[size_t(hit.material)];
        const SurfaceTexels texels = surface_texels(m, ctx.scene.textures, hit.surface);
        if (bounce == 0) {
            out.depth = hit.t * glm::length(ray.direction);
            out.position = hit.position;
            out.object = float(hit.instance);
            out.material = float(hit.material);
        }
        const Vec3 normal = surface_normals(hit.shading_normal, hit.tangent, texels).shading;
        if (!is_specular(m, texels) || bounce == kMaxSpecularBounces) {
            out.albedo = (m.metallic_roughness ? m.base_color : m.diffuse) * texels.base;
            out.normal = normal;
            return out;
        }
        const Vec3 incident = glm::normalize(ray.direction);
        const bool entering = glm::dot(incident, normal) < 0.0f;
        const Vec3 n = entering ? normal : -normal;
        Vec3 next = reflect_direction(incident, n);
        const bool glass =
            m.transmission * (m.metallic_roughness ? texels.transmission : 1.0f) >= 1.0f;
        if (glass) refract_direction(incident, n, entering ? 1.0f / m.ior : m.ior, next);
        ray =
            Ray{offset_ray_origin(hit.position, hit.geometric_normal, next), next, 0.0f, kInfinity};
    }
    return out;
}

}  // namespace

std::vector<ImageLayer> render_geometric_aovs(const Scene& scene, const Accelerator& accelerator,
                                              const TraceSettings& s, uint32_t aovs) {
    const AovContext ctx{scene, accelerator};
    const int width = s.width, height = s.height;
    auto wanted = [&](Aov aov) { return (aovs & aov_bit(aov)) != 0; };
    ImageLayer albedo("albedo", {"R", "G", "B"}, width, height);
    ImageLayer normal("N", {"X", "Y", "Z"}, width, height);
    ImageLayer depth("", {"Z"}, width, height);
    ImageLayer position("P", {"X", "Y", "Z"}, width, height);
    ImageLayer ids("id", {"object", "material"}, width, height);
    const bool want_ids = wanted(Aov::kObjectId) || wanted(Aov::kMaterialId);
    const CameraRays camera(ctx.scene.camera, width, height);
    const PixelRect region = region_of(s.region, width, height);
    const int samples = std::clamp(s.samples_per_pixel, 1, kMaxAovSamples);
    const uint64_t pixels = uint64_t(width) * uint64_t(height);
    parallel_for_tiles(
        width, height, 16,
        [&](const Tile& tile) {
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x) {
                    if (!region.contains(x, y)) continue;
                    const uint64_t pixel = uint64_t(y) * uint64_t(width) + uint64_t(x);
                    // The render's own camera samples (pixel_loop.h), so that depth averages
                    // what the depth method does.
                    glm::dvec3 a(0.0), n(0.0), p(0.0);
                    double z = 0.0;
                    for (int pass = 0; pass < samples; ++pass) {
                        SampleStream stream(s.sampler, s.seed, pixel, uint32_t(pass), pixels);
                        const Vec2 film = Vec2(float(x) + 0.5f, float(y) + 0.5f) +
                                          sample_filter_offset(s.filter, stream.next_2d());
                        const Vec2 lens = camera.uses_lens() ? stream.next_2d() : Vec2(0.5f);
                        const SurfaceSample sample =
                            trace_surface(ctx, camera.generate(film, lens));
                        a += glm::dvec3(sample.albedo);
                        n += glm::dvec3(sample.normal);
                        p += glm::dvec3(sample.position);
                        z += double(sample.depth);
                    }
                    const double w = 1.0 / double(samples);
                    auto store = [](float* out, glm::dvec3 v) {
                        for (int c = 0; c < 3; ++c) out[c] = float(v[c]);
                    };
                    store(albedo.at(x, y), a * w);
                    store(normal.at(x, y), n * w);
                    store(position.at(x, y), p * w);
                    depth.at(x, y)[0] = float(z * w);
                    if (!want_ids) continue;
                    const SurfaceSample centre =
                        trace_surface(ctx, camera.generate(Vec2(float(x) + 0.5f, float(y) + 0.5f)));
                    ids.at(x, y)[0] = centre.object;
                    ids.at(x, y)[1] = centre.material;
                }
        },
        [](int64_t, int64_t) {});
    std::vector<ImageLayer> layers;
    if (wanted(Aov::kAlbedo)) layers.push_back(std::move(albedo));
    if (wanted(Aov::kNormal)) layers.push_back(std::move(normal));
    if (wanted(Aov::kDepth)) layers.push_back(std::move(depth));
    if (wanted(Aov::kPosition)) layers.push_back(std::move(position));
    if (want_ids) {
        if (!wanted(Aov::kMaterialId) || !wanted(Aov::kObjectId)) {
            ImageLayer one("id", {wanted(Aov::kObjectId) ? "object" : "material"}, width, height);
            const size_t c = wanted(Aov::kObjectId) ? 0 : 1;
            for (size_t i = 0; i < pixels; ++i) one.values[i] = ids.values[2 * i + c];
            layers.push_back(std::move(one));
        } else {
            layers.push_back(std::move(ids));
        }
    }
    return layers;
}

}  // namespace glint
