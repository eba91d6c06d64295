// Compiled by scripts/check-cuda.sh for a CUDA target, never run: every piece of glint meant to
// run on a GPU is called here from a kernel, so nvcc checks it as device code (no virtual
// calls, no exceptions, no allocation, no host-only functions).
#include "accel/bvh.h"
#include "accel/intersect.h"
#include "core/frame.h"
#include "core/rng.h"
#include "shading/bsdf.h"
#include "shading/classic_shading.h"
#include "shading/fog.h"
#include "shading/light_sampler_view.h"
#include "shading/material_bsdf.h"
#include "shading/material_texels.h"
#include "shading/mip_texture.h"
#include "trace/sample_stream.h"

namespace glint {

struct DeviceScene {
    const BvhNode* nodes;
    const Vec3* positions;  // three per triangle
    const Material* materials;
    const TextureView* textures;
    MipTextureView mip;
    LightSamplerView lights;
    FogSettings fog;
};

__global__ void shade_one_bounce(DeviceScene scene, uint64_t seed, int width, Color* out) {
    const int pixel = int(blockIdx.x * blockDim.x + threadIdx.x);
    SampleStream samples(SamplerKind::kSobol, seed, uint64_t(pixel), 0, uint64_t(width));
    Vec2 film = samples.next_2d();
    Ray ray{Vec3(0.0f), glm::normalize(Vec3(film - Vec2(0.5f), -1.0f)), 0.0f, kInfinity};

    ShapeHit hit;
    bool found = false;
    traverse_bvh(scene.nodes, ray, kInfinity, [&](uint32_t first, uint32_t count, float& t_max) {
        for (uint32_t i = first; i < first + count; ++i) {
            ShapeHit candidate;
            const Vec3* p = scene.positions + 3 * i;
            if (intersect_triangle(ray, p[0], p[1], p[2], candidate) && candidate.t < t_max) {
                hit = candidate;
                t_max = candidate.t;
                found = true;
            }
        }
        return false;
    });
    Sphere sphere{Vec3(0.0f, 0.0f, -3.0f), 1.0f};
    ShapeHit sphere_hit;
    found |= intersect_sphere(ray, sphere, sphere_hit);
    if (!found) {
        out[pixel] = scene.lights.environment.radiance(ray.direction);
        return;
    }

    const Material& material = scene.materials[0];
    SurfaceCoordinates at;
    at.uv[0] = hit.uv;
    SurfaceTexels texels = surface_texels(material, scene.textures, at);
    texels.base *= Color(scene.mip.sample(hit.uv, 1.5f));
    if (coverage(material, texels.alpha) <= 0.0f) return;
    Vec3 n =
        perturbed_normal(glm::normalize(hit.geometric_normal), Vec4(1, 0, 0, 1), texels.normal);
    Bsdf bsdf = make_bsdf(material, texels, {n, n});
    Vec3 p = ray.origin + hit.t * ray.direction;

    Color radiance(0.0f);
    LightArrival arrival;
    if (scene.lights.sample_arrival(p, samples.next_1d(), samples.next_2d(), arrival))
        radiance += bsdf.eval(-ray.direction, arrival.wi) * arrival.radiance *
                    std::fabs(glm::dot(n, arrival.wi)) / arrival.pdf;
    BsdfSample next;
    if (bsdf.sample(-ray.direction, samples.next_1d(), samples.next_2d(), next))
        radiance += next.f * scene.lights.environment_pdf(next.wi) / next.pdf;
    LightEmission emission;
    if (scene.lights.sample_emission(samples.next_1d(), samples.next_2d(), samples.next_2d(),
                                     emission))
        radiance += emission.weight * bsdf.pdf(-ray.direction, emission.direction);

    Rng rng(seed, uint64_t(pixel));
    Frame frame = Frame::from_z(n);
    radiance += Color(frame.to_world(sample_cosine_hemisphere(Vec2(rng.next_float()))).z);
    out[pixel] = blend_fog(radiance, fog_factor(scene.fog, hit.t), scene.fog.color);
}

}  // namespace glint
