#include "shading/image_based_lighting.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/sobol.h"
#include "shading/microfacet.h"

namespace glint {

namespace {

constexpr int kAlbedoTableSize = 32;
constexpr int kPrefilterSamples = 128;
constexpr int kAlbedoSamples = 256;

std::array<float, 9> sh_basis(Vec3 d) {
    return {0.282095f,
            0.488603f * d.y,
            0.488603f * d.z,
            0.488603f * d.x,
            1.092548f * d.x * d.y,
            1.092548f * d.y * d.z,
            0.315392f * (3.0f * d.z * d.z - 1.0f),
            1.092548f * d.x * d.z,
            0.546274f * (d.x * d.x - d.y * d.y)};
}

// A low-discrepancy point of a fixed set, the same for every texel: the prefiltered maps and
// the table are deterministic and free of noise that changes from texel to texel.
Vec2 hammersley(uint32_t i, uint32_t n) {
    return Vec2((float(i) + 0.5f) / float(n), float(reverse_bits(i)) * 0x1p-32f);
}

// A micro-normal about +z distributed by D(m)·cosθm.
Vec3 sample_ggx_normal(float alpha, Vec2 u) {
    float a2 = alpha * alpha;
    float cos2 = (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x);
    float cos_theta = std::sqrt(std::max(0.0f, cos2)),
          sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos2));
    float phi = 2.0f * kPi * u.y;
    return Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

Texture texture_of(const TextureView& view) {
    Texture t;
    t.width = view.width;
    t.height = view.height;
    t.texels.assign(view.texels, view.texels + size_t(view.width) * size_t(view.height));
    return t;
}

}  // namespace

ImageBasedLighting::ImageBasedLighting(const EnvironmentView& environment)
    : environment_(environment), map_(texture_of(environment.map)) {
    const TextureView& map = environment.map;
    // Spherical harmonics: Σ L·Y·ΔΩ over the texels.
    for (int y = 0; y < map.height; ++y) {
        float v = (float(y) + 0.5f) / float(map.height);
        float solid_angle =
            (2.0f * kPi / float(map.width)) * (kPi / float(map.height)) * std::sin(kPi * v);
        for (int x = 0; x < map.width; ++x) {
            Vec2 uv((float(x) + 0.5f) / float(map.width), v);
            Vec3 d = environment.direction(uv);
            Color l = environment.intensity * Color(map.texel(x, y)) * solid_angle;
            std::array<float, 9> basis = sh_basis(d);
            for (int k = 0; k < 9; ++k) sh_[size_t(k)] += l * basis[size_t(k)];
        }
    }

    const int base_width = std::min(map.width, 256);
    for (int level = 1; level < kRoughnessLevels; ++level) {
        Texture& out = prefiltered_.emplace_back();
        out.width = std::max(16, base_width >> (level - 1));
        out.height = std::max(8, out.width / 2);
        out.texels.resize(size_t(out.width) * size_t(out.height));
        const float roughness = float(level) / float(kRoughnessLevels - 1);
        const float alpha = std::max(kMinAlpha, roughness * roughness);
        const float texel_solid_angle = 4.0f * kPi / (float(map.width) * float(map.height));
        tbb::parallel_for(0, out.height, [&](int y) {
            for (int x = 0; x < out.width; ++x) {
                Vec2 uv((float(x) + 0.5f) / float(out.width),
                        (float(y) + 0.5f) / float(out.height));
                // The lobe about the reflection direction r, with n = v = r (the split sum's
                // assumption); each sample read from the pyramid level its density covers.
                Vec3 r = environment.direction(uv);
                Frame frame = Frame::from_z(r);
                Color sum(0.0f);
                float weight = 0.0f;
                Ggx ggx{alpha};
                for (int i = 0; i < kPrefilterSamples; ++i) {
                    Vec3 m = sample_ggx_normal(alpha, hammersley(uint32_t(i), kPrefilterSamples));
                    Vec3 l = 2.0f * m.z * m - Vec3(0, 0, 1);
                    if (l.z <= 0.0f) continue;
                    float pdf = ggx.d(m) / 4.0f;
                    float sample_solid_angle = 1.0f / (float(kPrefilterSamples) * pdf);
                    float lod = std::max(
                        0.0f, 0.5f * std::log2(sample_solid_angle / texel_solid_angle) + 1.0f);
                    sum += environment_lookup(frame.to_world(l), lod) * l.z;
                    weight += l.z;
                }
                out.texels[size_t(y) * size_t(out.width) + size_t(x)] =
                    Vec4(weight > 0.0f ? sum / weight : Color(0.0f), 1.0f);
            }
        });
    }

    // The table: for each (n·v, roughness), the GGX lobe's ∫ f/F·cos split by Schlick's
    // F = F0 + (1 − F0)(1 − v·m)⁵ into the part that scales with F0 and the rest.
    albedo_table_.resize(size_t(kAlbedoTableSize) * kAlbedoTableSize);
    for (int j = 0; j < kAlbedoTableSize; ++j) {
        const float roughness = (float(j) + 0.5f) / float(kAlbedoTableSize);
        const Ggx ggx{std::max(kMinAlpha, roughness * roughness)};
        for (int i = 0; i < kAlbedoTableSize; ++i) {
            const float cos_v = (float(i) + 0.5f) / float(kAlbedoTableSize);
            const Vec3 wo(std::sqrt(1.0f - cos_v * cos_v), 0.0f, cos_v);
            double a = 0.0, b = 0.0;
            for (int k = 0; k < kAlbedoSamples; ++k) {
                Vec3 m = ggx.sample_visible(wo, hammersley(uint32_t(k), kAlbedoSamples));
                Vec3 wi = 2.0f * glm::dot(wo, m) * m - wo;
                if (wi.z <= 0.0f) continue;
                // f·cos / pdf with pdf = visible_pdf / (4 wo·m): G / G1(wo).
                float weight = ggx.g(wo, wi) / ggx.g1(wo);
                float fc = std::pow(1.0f - std::max(0.0f, glm::dot(wo, m)), 5.0f);
                a += double((1.0f - fc) * weight);
                b += double(fc * weight);
            }
            albedo_table_[size_t(j) * kAlbedoTableSize + size_t(i)] =
                Vec2(float(a / kAlbedoSamples), float(b / kAlbedoSamples));
        }
    }
}

Color ImageBasedLighting::environment_lookup(Vec3 d, float lod) const {
    const MipTextureView pyramid = map_.view();
    Vec2 uv = environment_.map_coordinates(d);
    lod = std::clamp(lod, 0.0f, float(pyramid.count - 1));
    int lower = int(lod);
    float t = lod - float(lower);
    Color c = equirect_texel(pyramid.levels[lower], uv);
    if (t > 0.0f && lower + 1 < pyramid.count)
        c = (1.0f - t) * c + t * equirect_texel(pyramid.levels[lower + 1], uv);
    return environment_.intensity * c;
}

Color ImageBasedLighting::irradiance(Vec3 n) const {
    // Â_l of the clamped cosine: π, 2π/3, π/4.
    constexpr float kBand[9] = {kPi,     2.0f * kPi / 3, 2.0f * kPi / 3, 2.0f * kPi / 3, kPi / 4,
                                kPi / 4, kPi / 4,        kPi / 4,        kPi / 4};
    std::array<float, 9> basis = sh_basis(n);
    Color e(0.0f);
    for (int k = 0; k < 9; ++k) e += kBand[k] * basis[size_t(k)] * sh_[size_t(k)];
    return glm::max(e, Color(0.0f));
}

Color ImageBasedLighting::prefiltered_radiance(Vec3 r, float roughness) const {
    float level = std::clamp(roughness, 0.0f, 1.0f) * float(kRoughnessLevels - 1);
    int lower = std::min(int(level), kRoughnessLevels - 2);
    float t = level - float(lower);
    auto at = [&](int k) {
        if (k == 0) return environment_lookup(r, 0.0f);
        // The prefiltered levels hold radiance with the intensity already applied.
        return equirect_texel(prefiltered_[size_t(k - 1)].view(), environment_.map_coordinates(r));
    };
    Color c = at(lower);
    if (t > 0.0f) c = (1.0f - t) * c + t * at(lower + 1);
    return c;
}

Vec2 ImageBasedLighting::specular_albedo(float n_dot_v, float roughness) const {
    // Bilinear in the table, whose entries sit at the cell centres.
    auto coordinate = [](float value, int& i0, float& t) {
        float x = std::clamp(value, 0.0f, 1.0f) * float(kAlbedoTableSize) - 0.5f;
        x = std::clamp(x, 0.0f, float(kAlbedoTableSize - 1));
        i0 = std::min(int(x), kAlbedoTableSize - 2);
        t = x - float(i0);
    };
    int i, j;
    float ti, tj;
    coordinate(n_dot_v, i, ti);
    coordinate(roughness, j, tj);
    auto at = [&](int a, int b) { return albedo_table_[size_t(b) * kAlbedoTableSize + size_t(a)]; };
    return (1 - tj) * ((1 - ti) * at(i, j) + ti * at(i + 1, j)) +
           tj * ((1 - ti) * at(i, j + 1) + ti * at(i + 1, j + 1));
}

}  // namespace glint
