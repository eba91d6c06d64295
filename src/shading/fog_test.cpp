#include "shading/fog.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/rng.h"
#include "scene/camera.h"

namespace glint {
namespace {

TEST(Fog, EachFormulaAtKnownDistances) {
    FogSettings fog;
    fog.mode = FogMode::kLinear;
    fog.start = 2.0f;
    fog.end = 10.0f;
    EXPECT_FLOAT_EQ(fog_factor(fog, 1.0f), 1.0f);  // clamped
    EXPECT_FLOAT_EQ(fog_factor(fog, 2.0f), 1.0f);
    EXPECT_FLOAT_EQ(fog_factor(fog, 6.0f), 0.5f);
    EXPECT_FLOAT_EQ(fog_factor(fog, 10.0f), 0.0f);
    EXPECT_FLOAT_EQ(fog_factor(fog, 50.0f), 0.0f);
    fog.mode = FogMode::kExp;
    fog.density = 0.3f;
    EXPECT_NEAR(fog_factor(fog, 4.0f), std::exp(-1.2f), 1e-6f);
    fog.mode = FogMode::kExp2;
    EXPECT_NEAR(fog_factor(fog, 4.0f), std::exp(-1.44f), 1e-6f);
    EXPECT_EQ(fog_factor(fog, kInfinity), 0.0f);
    EXPECT_EQ(blend_fog(Color(1, 0, 0), 0.25f, Color(0, 0, 1)), Color(0.25f, 0, 0.75f));
}

FogView view_of(const Camera& camera) {
    return {camera.eye(), camera.view_from_world(),
            camera.clip_from_view(1.0f) * camera.view_from_world()};
}

TEST(Fog, DepthFogChangesWhenTheCameraYawsButRangeFogDoesNot) {
    Vec3 eye(1, 2, 3), p(4, 2, -5);
    Camera straight = Camera::look_at(eye, p, Vec3(0, 1, 0), 60.0f);
    Camera turned = Camera::look_at(
        eye,
        eye +
            Vec3(glm::rotate(Mat4(1.0f), glm::radians(25.0f), Vec3(0, 1, 0)) * Vec4(p - eye, 0.0f)),
        Vec3(0, 1, 0), 60.0f);
    FogSettings fog;
    // View depth shrinks by cos 25° (here from 8.54 to 7.74); device depth, squeezed towards 1
    // by the projection, moves by about 1e-4.
    fog.distance = FogDistance::kViewDepth;
    EXPECT_GT(
        std::fabs(fog_distance(fog, view_of(straight), p) - fog_distance(fog, view_of(turned), p)),
        0.5f);
    fog.distance = FogDistance::kDeviceDepth;
    EXPECT_GT(
        std::fabs(fog_distance(fog, view_of(straight), p) - fog_distance(fog, view_of(turned), p)),
        5e-5f);
    fog.distance = FogDistance::kRange;
    EXPECT_NEAR(fog_distance(fog, view_of(straight), p), fog_distance(fog, view_of(turned), p),
                1e-5f);
    EXPECT_NEAR(fog_distance(fog, view_of(straight), p), glm::length(p - eye), 1e-5f);
}

TEST(Fog, DeviceDepthFollowsTheProjectionsNonLinearDepth) {
    Camera camera = Camera::look_at(Vec3(0), Vec3(0, 0, -1), Vec3(0, 1, 0), 60.0f);
    camera.near_clip = 0.5f;
    camera.far_clip = 100.0f;
    FogSettings fog;
    fog.distance = FogDistance::kDeviceDepth;
    const double n = 0.5, f = 100.0;
    for (double d : {0.5, 1.0, 2.0, 10.0, 50.0, 100.0}) {
        // OpenGL: z_ndc = (f + n)/(f − n) − 2fn/((f − n)·d), depth = (z_ndc + 1)/2.
        double expected = 0.5 * ((f + n) / (f - n) - 2.0 * f * n / ((f - n) * d)) + 0.5;
        EXPECT_NEAR(fog_distance(fog, view_of(camera), Vec3(0, 0, -float(d))), expected, 1e-5) << d;
    }
    fog.distance = FogDistance::kViewDepth;
    EXPECT_NEAR(fog_distance(fog, view_of(camera), Vec3(0.3f, 0.2f, -7)), 7.0f, 1e-5f);
    fog.distance = FogDistance::kPlane;
    fog.plane = Vec4(0, 1, 0, -1);  // y = 1
    EXPECT_NEAR(fog_distance(fog, view_of(camera), Vec3(5, 4, 2)), 3.0f, 1e-6f);
}

TEST(HeightFog, AnalyticIntegralMatchesNumericalIntegration) {
    Rng rng(9, 9);
    HeightFogLayer layer{0.3f, 0.7f, 1.5f};
    for (int i = 0; i < 200; ++i) {
        Vec3 origin(rng.next_float() * 10 - 5, rng.next_float() * 6 - 1, rng.next_float() * 10 - 5);
        float z = 1.0f - 2.0f * rng.next_float(), phi = 2.0f * kPi * rng.next_float();
        float s = std::sqrt(1.0f - z * z);
        Vec3 d(s * std::cos(phi), z, s * std::sin(phi));  // y is the height axis
        float t0 = rng.next_float() * 2.0f, t1 = t0 + rng.next_float() * 20.0f;
        double numeric = 0.0;
        const int steps = 20000;
        for (int k = 0; k < steps; ++k) {
            double t = t0 + (t1 - t0) * (k + 0.5) / steps;
            numeric +=
                layer.density * std::exp(-layer.falloff * (origin.y + t * d.y - layer.height));
        }
        numeric *= (t1 - t0) / steps;
        EXPECT_NEAR(height_fog_optical_depth(layer, origin, d, t0, t1), numeric,
                    1e-4 * std::max(1.0, numeric))
            << i;
    }
}

TEST(HeightFog, LevelRaysUseTheLimitAndOpacityIsCapped) {
    HeightFog fog;
    fog.enabled = true;
    fog.layers[0] = {0.2f, 0.5f, 0.0f};
    fog.max_opacity = 0.6f;
    // Level: the density is constant along the ray, so the optical depth is density·length.
    EXPECT_NEAR(height_fog_optical_depth(fog.layers[0], Vec3(0), Vec3(1, 0, 0), 0.0f, 3.0f), 0.6f,
                1e-6f);
    EXPECT_FLOAT_EQ(height_fog_amount(fog, Vec3(0), Vec3(1, 0, 0), 1000.0f), 0.6f);
    fog.cutoff_distance = 50.0f;
    EXPECT_EQ(height_fog_amount(fog, Vec3(0), Vec3(1, 0, 0), 60.0f), 0.0f);
    // Upwards to infinity the integral converges: density/(falloff·dy) at the origin height.
    fog.max_opacity = 1.0f;
    fog.cutoff_distance = 0.0f;
    EXPECT_NEAR(height_fog_amount(fog, Vec3(0), Vec3(0, 1, 0), kInfinity),
                1.0f - std::exp(-0.2f / 0.5f), 1e-5f);
}

// Unreal's directional inscattering: added on top of the capped fog, from its own start
// distance, not capped at max_opacity. Level rays through a layer at the eye's height see a
// constant density, so every optical depth is density × length.
TEST(HeightFog, DirectionalInscatteringHasItsOwnStartAndNoCap) {
    FogSettings settings;
    HeightFog& fog = settings.height;
    fog.enabled = true;
    fog.layers[0] = {0.01f, 0.5f, 0.0f};
    fog.max_opacity = 0.3f;
    fog.start_distance = 10.0f;
    fog.inscattering = Color(0.2f, 0.4f, 0.6f);
    fog.directional_inscattering = Color(1.0f, 0.5f, 0.25f);
    fog.directional_exponent = 1.0f;
    fog.directional_start_distance = 50.0f;
    // The light shines towards −x: looking along +x the lobe is 1, along −x it is 0.
    const FogContext context{&settings, Vec3(-1, 0, 0), true};
    const Color surface(1.0f);
    auto expect_near = [](Color got, Color want, const char* what) {
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(got[c], want[c], 1e-5f) << what << ", channel " << c;
    };
    // 40 m: the main fog over [10, 40] (optical 0.3), no directional light before 50 m.
    const float main_40 = 1.0f - std::exp(-0.3f);
    expect_near(apply_height_fog(context, surface, Vec3(0), Vec3(1, 0, 0), 40.0f),
                surface * (1.0f - main_40) + fog.inscattering * main_40, "40 m");
    // 150 m: the main fog capped at 0.3; the directional share over [50, 150] (optical 1),
    // uncapped, on top.
    const float directional_150 = 1.0f - std::exp(-1.0f);
    expect_near(
        apply_height_fog(context, surface, Vec3(0), Vec3(1, 0, 0), 150.0f),
        surface * 0.7f + fog.inscattering * 0.3f + fog.directional_inscattering * directional_150,
        "150 m");
    // Looking away from the light only the main fog shows.
    expect_near(apply_height_fog(context, surface, Vec3(0), Vec3(-1, 0, 0), 150.0f),
                surface * 0.7f + fog.inscattering * 0.3f, "away from the light");
    // Beyond the cutoff, neither.
    fog.cutoff_distance = 100.0f;
    expect_near(apply_height_fog(context, surface, Vec3(0), Vec3(1, 0, 0), 150.0f), surface,
                "beyond the cutoff");
}

}  // namespace
}  // namespace glint
