#pragma once

#include <cmath>

#include "core/math.h"
#include "scene/texture.h"
#include "shading/sampling.h"

namespace glint {

// Bilinear lookup in an equirectangular map: wrapping round in azimuth, clamped at the poles.
GLINT_HD inline Color equirect_texel(const TextureView& map, Vec2 uv) {
    float x = uv.x * float(map.width) - 0.5f, y = uv.y * float(map.height) - 0.5f;
    float fx = std::floor(x), fy = std::floor(y);
    float ax = x - fx, ay = y - fy;
    auto wrap = [&](int i) { return ((i % map.width) + map.width) % map.width; };
    auto clamp_row = [&](int j) { return std::clamp(j, 0, map.height - 1); };
    int x0 = wrap(int(fx)), x1 = wrap(int(fx) + 1);
    int y0 = clamp_row(int(fy)), y1 = clamp_row(int(fy) + 1);
    Vec4 t = (1 - ay) * ((1 - ax) * map.texel(x0, y0) + ax * map.texel(x1, y0)) +
             ay * ((1 - ax) * map.texel(x0, y1) + ax * map.texel(x1, y1));
    return Color(t);
}

// A piecewise-constant 2D distribution over a map's texels. row_cdf: height + 1 entries from 0
// to 1; column_cdf: height rows of width + 1 entries, each from 0 to 1; texel_probability:
// height × width, summing to 1.
struct TexelDistribution {
    const float* row_cdf = nullptr;
    const float* column_cdf = nullptr;
    const float* texel_probability = nullptr;
};

// The environment (scene/environment.h) as plain data, with the queries the integrators make:
// radiance along a direction, and importance sampling by a piecewise-constant 2D distribution
// over the map's texels (luminance × sin θ, so that a texel's chance follows its power), whose
// density in solid angle is p_uv / (2π² sin θ). Without a map: the constant radiance, sampled
// uniformly over the sphere. Two distributions: `sample` follows the map's power, for estimators
// that have nothing else (the light tracer's emission, the classic integrators' environment
// rays); `sample_next_event` is MIS-compensated (Karlík et al. 2019: the power above its mean),
// for next events that BSDF sampling, weighed by MIS, completes where the map is dim.
struct EnvironmentView {
    TextureView map;  // texels == nullptr: constant
    Color constant{0.0f};
    float intensity = 1.0f;
    float cos_rotation = 1.0f, sin_rotation = 0.0f;
    TexelDistribution power, compensated;

    GLINT_HD bool has_map() const { return map.texels != nullptr; }

    // (u, v) of the map for a world direction (need not be unit).
    GLINT_HD Vec2 map_coordinates(Vec3 d) const {
        d = glm::normalize(d);
        Vec3 e(d.x * cos_rotation - d.z * sin_rotation, d.y,
               d.x * sin_rotation + d.z * cos_rotation);
        float u = 0.5f + std::atan2(e.z, e.x) * (0.5f / kPi);
        float v = std::acos(std::clamp(e.y, -1.0f, 1.0f)) / kPi;
        return Vec2(u - std::floor(u), v);
    }

    // The unit world direction at map coordinates (u, v).
    GLINT_HD Vec3 direction(Vec2 uv) const {
        float phi = 2.0f * kPi * (uv.x - 0.5f), theta = kPi * uv.y;
        float s = std::sin(theta);
        Vec3 e(s * std::cos(phi), std::cos(theta), s * std::sin(phi));
        return Vec3(e.x * cos_rotation + e.z * sin_rotation, e.y,
                    -e.x * sin_rotation + e.z * cos_rotation);
    }

    GLINT_HD Color map_texel(Vec2 uv) const { return equirect_texel(map, uv); }

    GLINT_HD Color radiance(Vec3 d) const {
        if (!has_map()) return constant;
        return intensity * map_texel(map_coordinates(d));
    }

    // Samples a unit direction towards the environment; false where none can be taken.
    GLINT_HD bool sample(Vec2 u, Vec3& wi, Color& radiance_out, float& pdf_out) const {
        return sample_from(power, u, wi, radiance_out, pdf_out);
    }
    GLINT_HD bool sample_next_event(Vec2 u, Vec3& wi, Color& radiance_out, float& pdf_out) const {
        return sample_from(compensated, u, wi, radiance_out, pdf_out);
    }

    // The solid-angle densities with which sample() and sample_next_event() give unit `wi`.
    GLINT_HD float pdf(Vec3 wi) const { return pdf_of(power, wi); }
    GLINT_HD float next_event_pdf(Vec3 wi) const { return pdf_of(compensated, wi); }

  private:
    GLINT_HD bool sample_from(const TexelDistribution& d, Vec2 u, Vec3& wi, Color& radiance_out,
                              float& pdf_out) const {
        if (!has_map()) {
            wi = sample_uniform_sphere(u);
            radiance_out = constant;
            pdf_out = kUniformSpherePdf;
            return true;
        }
        const int w = map.width, h = map.height;
        float dv;
        int y = pick(d.row_cdf, h, u.y, dv);
        const float* columns = d.column_cdf + size_t(y) * size_t(w + 1);
        float du;
        int x = pick(columns, w, u.x, du);
        Vec2 uv((float(x) + du) / float(w), (float(y) + dv) / float(h));
        float sin_theta = std::sin(kPi * uv.y);
        if (!(sin_theta > 1e-6f)) return false;
        pdf_out = d.texel_probability[size_t(y) * size_t(w) + size_t(x)] * float(w) * float(h) /
                  (2.0f * kPi * kPi * sin_theta);
        if (!(pdf_out > 0.0f)) return false;
        wi = direction(uv);
        radiance_out = radiance(wi);
        return true;
    }

    GLINT_HD float pdf_of(const TexelDistribution& d, Vec3 wi) const {
        if (!has_map()) return kUniformSpherePdf;
        Vec2 uv = map_coordinates(wi);
        float sin_theta = std::sin(kPi * uv.y);
        if (!(sin_theta > 1e-6f)) return 0.0f;
        int x = std::min(int(uv.x * float(map.width)), map.width - 1);
        int y = std::min(int(uv.y * float(map.height)), map.height - 1);
        return d.texel_probability[size_t(y) * size_t(map.width) + size_t(x)] * float(map.width) *
               float(map.height) / (2.0f * kPi * kPi * sin_theta);
    }

    // The interval i of a cdf of n intervals that holds u (never one of zero width), and where
    // in it u lies, in [0, 1).
    GLINT_HD static int pick(const float* cdf, int n, float u, float& offset) {
        int lo = 1, hi = n;  // the first index in [1, n] whose cdf exceeds u
        while (lo < hi) {
            int mid = lo + (hi - lo) / 2;
            if (cdf[mid] > u)
                hi = mid;
            else
                lo = mid + 1;
        }
        int i = lo - 1;
        float width = cdf[i + 1] - cdf[i];
        offset = width > 0.0f ? std::clamp((u - cdf[i]) / width, 0.0f, 0.99999994f) : 0.5f;
        return i;
    }
};

}  // namespace glint
