#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rng.h"
#include "shading/environment_light.h"
#include "shading/sampling.h"

// The environment's map convention, its sampling density against the samples it draws, and
// importance sampling against uniform sampling of the same integral.

namespace glint {
namespace {

// A sky with a sharp, bright sun: what importance sampling is for.
Scene sky_scene(int width, float rotation_degrees = 0.0f) {
    Scene scene;
    Texture map;
    map.width = width;
    map.height = width / 2;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            float v = (float(y) + 0.5f) / float(map.height);
            Color sky = v < 0.5f ? Color(0.2f, 0.4f, 0.9f) * (1.0f - v) : Color(0.1f);
            bool sun = x == width / 8 && y == map.height / 4;
            map.texels.emplace_back(sun ? Color(2000.0f, 1800.0f, 1500.0f) : sky, 1.0f);
        }
    scene.textures.push_back(map);
    scene.environment.map = 0;
    scene.environment.intensity = 2.0f;
    scene.environment.rotation_degrees = rotation_degrees;
    return scene;
}

TEST(Environment, MapConventionIsBlendersForAYUpWorld) {
    Scene scene = sky_scene(64);
    EnvironmentLight light(scene);
    const EnvironmentView& env = light.view();
    auto expect_uv = [&](Vec3 d, Vec2 uv) {
        Vec2 got = env.map_coordinates(d);
        EXPECT_NEAR(got.x, uv.x, 1e-5f) << d.x << "," << d.y << "," << d.z;
        EXPECT_NEAR(got.y, uv.y, 1e-5f) << d.x << "," << d.y << "," << d.z;
    };
    expect_uv(Vec3(1, 0, 0), Vec2(0.5f, 0.5f));   // the centre looks along +x
    expect_uv(Vec3(0, 0, 1), Vec2(0.75f, 0.5f));  // a quarter to the right, +z
    expect_uv(Vec3(0, 0, -1), Vec2(0.25f, 0.5f));
    EXPECT_NEAR(env.map_coordinates(Vec3(0, 1, 0.001f)).y, 0.0f, 1e-3f);  // the top row is up
    EXPECT_NEAR(env.map_coordinates(Vec3(0, -1, 0.001f)).y, 1.0f, 1e-3f);

    // A rotation of 90° turns +x (the map's centre) towards −z.
    EnvironmentLight turned(sky_scene(64, 90.0f));
    Vec2 uv = turned.view().map_coordinates(Vec3(0, 0, -1));
    EXPECT_NEAR(uv.x, 0.5f, 1e-5f);
    EXPECT_NEAR(uv.y, 0.5f, 1e-5f);
    for (Vec2 probe : {Vec2(0.1f, 0.3f), Vec2(0.7f, 0.8f), Vec2(0.95f, 0.05f)}) {
        Vec2 back = turned.view().map_coordinates(turned.view().direction(probe));
        EXPECT_NEAR(back.x, probe.x, 1e-5f);
        EXPECT_NEAR(back.y, probe.y, 1e-5f);
    }
}

// Both distributions: by the map's power (sample, pdf) and MIS-compensated (sample_next_event,
// next_event_pdf).
TEST(Environment, SamplesCarryTheDensityThatPdfGivesAndItIntegratesToOne) {
    for (bool compensated : {false, true})
        for (float rotation : {0.0f, 37.0f}) {
            SCOPED_TRACE(std::string(compensated ? "compensated" : "power") + ", rotation " +
                         std::to_string(rotation));
            Scene scene = sky_scene(64, rotation);
            EnvironmentLight light(scene);
            const EnvironmentView& env = light.view();
            auto sample = [&](Vec2 u, Vec3& wi, Color& radiance, float& pdf) {
                return compensated ? env.sample_next_event(u, wi, radiance, pdf)
                                   : env.sample(u, wi, radiance, pdf);
            };
            auto pdf_of = [&](Vec3 wi) {
                return compensated ? env.next_event_pdf(wi) : env.pdf(wi);
            };
            Rng rng(3, 0);
            for (int i = 0; i < 2000; ++i) {
                Vec3 wi;
                Color radiance;
                float pdf;
                if (!sample(Vec2(rng.next_float(), rng.next_float()), wi, radiance, pdf)) continue;
                ASSERT_NEAR(glm::length(wi), 1.0f, 1e-5f);
                // Texel edges are where the two can disagree by rounding: allow a few in 2000.
                EXPECT_NEAR(pdf_of(wi), pdf, 1e-3f * pdf + 1e-6f);
                EXPECT_NEAR(luminance(radiance), luminance(env.radiance(wi)), 1e-4f);
            }
            // ∫ pdf dω = 1 over a grid four times finer than the map, dω = 2π² sin θ du dv.
            const int nu = 4 * env.map.width, nv = 4 * env.map.height;
            double sum = 0.0;
            for (int j = 0; j < nv; ++j)
                for (int i = 0; i < nu; ++i) {
                    Vec2 uv((float(i) + 0.5f) / float(nu), (float(j) + 0.5f) / float(nv));
                    sum += pdf_of(env.direction(uv)) * 2.0 * kPi * kPi * std::sin(kPi * uv.y) /
                           (double(nu) * double(nv));
                }
            EXPECT_NEAR(sum, 1.0, 1e-3);
        }
}

// What next events are compensated for: combined by MIS (power heuristic) with cosine-weighted
// BSDF samples, a compensated environment sample leaves the sky below its mean to the BSDF and
// spends itself on the sun — the same irradiance at less variance than MIS with the power
// distribution. (Duck under scenes/sky.hdr at 64 spp: relMSE 0.00078 against 0.00085.)
TEST(Environment, CompensatedNextEventsLowerTheVarianceOfMis) {
    Scene scene = sky_scene(128);
    EnvironmentLight light(scene);
    const EnvironmentView& env = light.view();
    auto estimate = [&](bool compensated, uint64_t seed) {
        Rng rng(seed, 0);
        const int n = 40000;
        double sum = 0.0, sum2 = 0.0;
        for (int i = 0; i < n; ++i) {
            double value = 0.0;
            auto light_pdf = [&](Vec3 w) {
                return compensated ? env.next_event_pdf(w) : env.pdf(w);
            };
            Vec3 wi;
            Color radiance;
            float pdf;
            const Vec2 u(rng.next_float(), rng.next_float());
            if (compensated ? env.sample_next_event(u, wi, radiance, pdf)
                            : env.sample(u, wi, radiance, pdf)) {
                const float cos = std::max(0.0f, wi.y), bsdf = cos / kPi;
                value += luminance(radiance) * cos / pdf * pdf * pdf / (pdf * pdf + bsdf * bsdf);
            }
            // A cosine-weighted direction about +y.
            const Vec3 local = sample_cosine_hemisphere(Vec2(rng.next_float(), rng.next_float()));
            const Vec3 w(local.x, local.z, local.y);
            const float bsdf = local.z / kPi, lp = light_pdf(w);
            if (bsdf > 0.0f)
                value += luminance(env.radiance(w)) * local.z / bsdf * bsdf * bsdf /
                         (bsdf * bsdf + lp * lp);
            sum += value;
            sum2 += value * value;
        }
        const double mean = sum / n;
        return std::pair{mean, (sum2 / n - mean * mean) / n};
    };
    auto [power_mean, power_variance] = estimate(false, 5);
    // The same random numbers for both (identical distributions would give a ratio of exactly 1).
    auto [compensated_mean, compensated_variance] = estimate(true, 5);
    EXPECT_NEAR(compensated_mean, power_mean,
                4.0 * std::sqrt(power_variance + compensated_variance));
    EXPECT_LT(compensated_variance, 0.95 * power_variance);  // measured: 0.90
}

TEST(Environment, ImportanceSamplingHasTheMeanOfUniformSamplingAtAFractionOfTheVariance) {
    Scene scene = sky_scene(128);
    EnvironmentLight light(scene);
    const EnvironmentView& env = light.view();
    // The irradiance of an upward-facing surface, ∫ L·max(0, ω_y) dω, by both estimators.
    auto estimate = [&](bool importance, uint64_t seed) {
        Rng rng(seed, 0);
        const int n = 20000;
        double sum = 0.0, sum2 = 0.0;
        for (int i = 0; i < n; ++i) {
            Vec2 u(rng.next_float(), rng.next_float());
            Vec3 wi;
            Color radiance;
            float pdf;
            double value = 0.0;
            if (importance) {
                if (env.sample(u, wi, radiance, pdf))
                    value = luminance(radiance) * std::max(0.0f, wi.y) / pdf;
            } else {
                wi = sample_uniform_sphere(u);
                value = luminance(env.radiance(wi)) * std::max(0.0f, wi.y) / kUniformSpherePdf;
            }
            sum += value;
            sum2 += value * value;
        }
        double mean = sum / n;
        return std::pair{mean, (sum2 / n - mean * mean) / n};  // mean, variance of the mean
    };
    auto [importance_mean, importance_variance] = estimate(true, 1);
    auto [uniform_mean, uniform_variance] = estimate(false, 2);
    EXPECT_NEAR(importance_mean, uniform_mean,
                4.0 * std::sqrt(importance_variance + uniform_variance));
    EXPECT_LT(importance_variance, 0.05 * uniform_variance);
    // And both against the map's own sum over texels.
    double exact = 0.0;
    const TextureView& map = env.map;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            Vec2 uv((float(x) + 0.5f) / float(map.width), (float(y) + 0.5f) / float(map.height));
            Vec3 d = env.direction(uv);
            exact += luminance(env.intensity * Color(map.texel(x, y))) * std::max(0.0f, d.y) *
                     (2.0 * kPi / map.width) * (kPi / map.height) * std::sin(kPi * uv.y);
        }
    EXPECT_NEAR(importance_mean, exact, 0.03 * exact);
}

TEST(Environment, WithoutAMapItIsTheConstantBackgroundSampledUniformly) {
    Scene scene;
    scene.background = Color(0.5f, 0.25f, 1.0f);
    EnvironmentLight light(scene);
    EXPECT_EQ(light.radiance(Vec3(0.3f, -0.2f, 0.9f)), scene.background);
    EXPECT_FLOAT_EQ(light.view().pdf(Vec3(0, 1, 0)), kUniformSpherePdf);
    EXPECT_NEAR(light.luminance_integral(), 4.0 * kPi * luminance(scene.background), 1e-4);
}

}  // namespace
}  // namespace glint
