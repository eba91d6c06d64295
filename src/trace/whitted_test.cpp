#include "trace/whitted.h"

#include <gtest/gtest.h>

#include "io/scene_loader.h"
#include "render/renderer.h"
#include "support/test_support.h"
#include "trace/camera_rays.h"

namespace glint {
namespace {

TEST(Raycast, PlaneUnderAPointLightMatchesTheClosedForm) {
    // Albedo ρ, intensity I at height h, inverse-square law, no ambient: ρ·I·cosθ/d² = ρ·I·h/d³.
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 48, "height": 32, "integrator": "raycast", "filter": "point"},
        "camera": {"eye": [0, 3, 4], "look_at": [0, 0, 0], "fov": 60},
        "materials": {"m": {"base_color": [0.5, 0.25, 0.8]}},
        "lights": [{"type": "point", "position": [0.5, 2, -0.5], "intensity": 7}],
        "objects": [{"type": "plane", "material": "m"}]})");
    Image image = render(scene, 1, nullptr);
    CameraRays rays(scene.camera, 48, 32);
    int lit = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            Color expected(0.0f);
            if (r.direction.y < 0.0f) {
                Vec3 p = r.at(-r.origin.y / r.direction.y);
                float d = glm::length(Vec3(0.5f, 2, -0.5f) - p);
                expected = Color(0.5f, 0.25f, 0.8f) * (7.0f * 2.0f / (d * d * d));
                ++lit;
            }
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(image.at(x, y)[c], expected[c], 1e-4f * std::max(1.0f, expected[c]));
        }
    EXPECT_GT(lit, 1000);
}

TEST(Raycast, TheLecturesFormulaHoldsUnderTheLight) {
    // attenuation (1, 0, 0): no falloff; straight below the light cosθ = 1, so the pixel is
    // base·(intensity + ambient).
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 9, "height": 9, "integrator": "raycast", "filter": "point"},
        "camera": {"eye": [0, 10, 0.001], "look_at": [0, 0, 0], "fov": 10},
        "ambient": [0.1, 0.1, 0.1],
        "materials": {"m": {"base_color": [0.6, 0.4, 0.2]}},
        "lights": [{"type": "point", "position": [0, 5, 0], "intensity": 0.7, "attenuation": [1, 0, 0]}],
        "objects": [{"type": "plane", "material": "m"}]})");
    Image image = render(scene, 1, nullptr);
    Color expected = Color(0.6f, 0.4f, 0.2f) * (0.7f + 0.1f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(4, 4)[c], expected[c], 1e-5f);
}

TEST(Raycast, ShadowsBlockPointLights) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 9, "height": 9, "integrator": "raycast", "filter": "point"},
        "camera": {"eye": [0, 10, 0.001], "look_at": [0, 0, 0], "fov": 10},
        "lights": [{"type": "point", "position": [0, 5, 0], "intensity": 1, "attenuation": [1, 0, 0]}],
        "objects": [{"type": "plane"}, {"type": "polygon", "vertices": [[-0.1, 2, -0.1], [0.1, 2, -0.1], [0.1, 2, 0.1], [-0.1, 2, 0.1]],
                     "material": {"base_color": [0, 0, 0]}}]})");
    Image image = render(scene, 1, nullptr);
    EXPECT_EQ(image.at(4, 4), Color(0.0f));  // the blocker, black
    scene.instances.pop_back();
    image = render(scene, 1, nullptr);
    EXPECT_NEAR(image.at(4, 4).x, 0.8f, 1e-5f);  // default albedo 0.8, lit
}

TEST(Whitted, AMirrorShowsTheReflectedSceneExactly) {
    // A perfect mirror floor and an unlit red ball above it: every pixel whose ray reflects off
    // the floor into the ball is exactly the ball's colour, and the others the background.
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 48, "integrator": "whitted", "filter": "point", "background": [0, 0, 0.25]},
        "camera": {"eye": [0, 0.6, 3], "look_at": [0, -0.3, -2], "fov": 50},
        "objects": [
            {"type": "plane", "material": {"base_color": [1, 1, 1], "reflectivity": 1}},
            {"type": "sphere", "center": [0, 0.8, -2], "radius": 0.5,
             "material": {"base_color": [0.9, 0.1, 0.2], "unlit": true}}]})");
    Image image = render(scene, 1, nullptr);
    CameraRays rays(scene.camera, 64, 48);
    int reflected_ball = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            // Does the direct ray hit the ball first? Then skip: not a reflection.
            Vec3 oc = r.origin - Vec3(0, 0.8f, -2);
            float b = glm::dot(oc, r.direction), c = glm::dot(oc, oc) - 0.25f;
            if (b * b - c >= 0.0f || r.direction.y >= 0.0f) continue;
            Vec3 p = r.at(-r.origin.y / r.direction.y);
            Vec3 d = Vec3(r.direction.x, -r.direction.y, r.direction.z);
            oc = p - Vec3(0, 0.8f, -2);
            b = glm::dot(oc, d);
            c = glm::dot(oc, oc) - 0.25f;
            float disc = b * b - c;
            if (std::fabs(disc) < 1e-3f) continue;  // grazing the ball's outline: too close to call
            Color expected = disc > 0.0f ? Color(0.9f, 0.1f, 0.2f) : Color(0, 0, 0.25f);
            reflected_ball += disc > 0.0f;
            ASSERT_EQ(image.at(x, y), expected) << x << "," << y;
        }
    EXPECT_GT(reflected_ball, 20);
}

TEST(Whitted, GlassPassesLightAndMaxDepthStopsRecursion) {
    // Looking through a glass slab (a thin box) at an unlit backdrop: most light comes through
    // (two interfaces at normal incidence keep (1 − 0.04)² of it, plus inter-reflections).
    const char* json = R"({
        "render": {"width": 8, "height": 8, "integrator": "whitted", "filter": "point"},
        "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "fov": 5},
        "objects": [
            {"type": "box", "min": [-1, -1, -0.1], "max": [1, 1, 0.1], "material": {"transmission": 1, "ior": 1.5}},
            {"type": "plane", "point": [0, 0, -3], "normal": [0, 0, 1], "material": {"base_color": [1, 1, 1], "unlit": true}}]})";
    test::SceneJob scene = test::scene_from_json(json);
    Image image = render(scene, 1, nullptr);
    float through = image.at(4, 4).x;
    EXPECT_NEAR(through, 0.96f * 0.96f, 0.01f);
    scene.settings.max_depth =
        0;  // no secondary rays at all: the glass shows nothing of the backdrop
    image = render(scene, 1, nullptr);
    EXPECT_LT(image.at(4, 4).x, 0.01f);
}

TEST(Whitted, NoPixelIsNaNOrInfinite) {
    Diagnostics diagnostics;
    std::vector<test::SceneJob> scenes;
    scenes.push_back(default_scene(diagnostics));
    scenes.push_back(test::scene_from_json(
        R"({"lights": [{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0]}],
        "objects": [{"type": "sphere", "material": {"transmission": 1, "ior": 2.4}},
                    {"type": "sphere", "radius": 0.5, "material": {"reflectivity": 0.5, "transmission": 0.5}},
                    {"type": "plane", "point": [0, -1, 0]}]})"));
    for (test::SceneJob& scene : scenes) {
        for (const char* integrator : {"raycast", "whitted"}) {
            scene.settings.method = parse_method(integrator, "", "");
            scene.settings.width = 40;
            scene.settings.height = 30;
            scene.settings.samples_per_pixel = 2;
            scene.settings.light_samples = 4;
            Image image = render(scene, 0, nullptr);
            for (const Color& c : image.pixels) ASSERT_TRUE(is_finite(c)) << integrator;
        }
    }
}

// No shadow acne and no light leaks at any scale: the same lit floor in micrometres, metres and
// kilometres, and far from the origin, shades exactly as the closed form says (a self-shadowing
// shadow ray would make pixels black), and a closed box keeps an outside light out.
class ScaleInvariance : public ::testing::TestWithParam<std::pair<float, float>> {};

TEST_P(ScaleInvariance, LitFloorHasNoAcneAndClosedBoxNoLeaks) {
    auto [scale, offset] = GetParam();
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 32, "height": 32, "integrator": "raycast", "filter": "point"},
        "camera": {"eye": [0, 3, 3], "look_at": [0, 0, 0], "fov": 40},
        "lights": [{"type": "point", "position": [0.3, 2, 0.2], "intensity": 0.5, "attenuation": [1, 0, 0]}],
        "objects": [{"type": "polygon", "vertices": [[-50, 0, -50], [-50, 0, 50], [50, 0, 50], [50, 0, -50]]}]})");
    Transform place = Transform::translate(Vec3(offset)) * Transform::scale(Vec3(scale));
    // A tilted floor, so that its points do not fall on exactly representable coordinates.
    Transform tilt = Transform::rotate(13.0f, Vec3(1, 0, 0.4f));
    scene.instances[0].world_from_object = place * tilt;
    scene.lights[0].position = place.point(scene.lights[0].position);
    Camera c = scene.camera;
    scene.camera =
        Camera::look_at(place.point(Vec3(0, 3, 3)), place.point(Vec3(0.0f)), Vec3(0, 1, 0), 40.0f);
    scene.camera.near_clip = c.near_clip * scale;
    scene.camera.far_clip = c.far_clip * scale;
    Image image = render(scene, 0, nullptr);
    CameraRays rays(scene.camera, 32, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            Vec3 n = glm::normalize(tilt.normal(Vec3(0, 1, 0))), on_plane(offset);
            float denominator = glm::dot(r.direction, n);
            if (!(denominator < 0.0f)) continue;
            Vec3 p = r.at(glm::dot(on_plane - r.origin, n) / denominator);
            float cos_theta =
                std::max(0.0f, glm::dot(n, glm::normalize(scene.lights[0].position - p)));
            ASSERT_NEAR(image.at(x, y).x, 0.8f * 0.5f * cos_theta, 2e-3f) << x << "," << y;
        }

    // A closed box (one-sided walls facing in would leak; these are two-sided boxes) with the
    // light outside: the floor inside stays black.
    test::SceneJob boxed = test::scene_from_json(R"({
        "render": {"width": 8, "height": 8, "integrator": "raycast", "filter": "point"},
        "lights": [{"type": "point", "position": [0, 5, 0], "intensity": 1, "attenuation": [1, 0, 0]}],
        "objects": [{"type": "box", "min": [-1, 0, -1], "max": [1, 1, 1]}]})");
    boxed.instances[0].world_from_object = place;
    boxed.lights[0].position = place.point(boxed.lights[0].position);
    boxed.camera = Camera::look_at(place.point(Vec3(0.2f, 0.5f, 0.3f)),
                                   place.point(Vec3(0, 0, 0.1f)), Vec3(0, 1, 0), 60.0f);
    boxed.camera.near_clip = 1e-3f * scale;
    image = render(boxed, 0, nullptr);
    for (const Color& pixel : image.pixels) ASSERT_EQ(pixel, Color(0.0f));
}

INSTANTIATE_TEST_SUITE_P(Scales, ScaleInvariance,
                         ::testing::Values(std::make_pair(1e-3f, 0.0f), std::make_pair(1.0f, 0.0f),
                                           std::make_pair(1e3f, 0.0f), std::make_pair(1.0f, 1e4f)));

}  // namespace
}  // namespace glint
