#include "trace/integrator.h"

#include <gtest/gtest.h>

#include <cstring>

#include "render/renderer.h"
#include "support/test_support.h"
#include "trace/camera_rays.h"

namespace glint {
namespace {

// A unit sphere at the origin seen from z = 5, above a floor plane at y = −1.
const char* kSphereAndPlane = R"({
    "render": {"width": 64, "height": 48, "spp": 1},
    "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "fov": 40},
    "objects": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 1},
        {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0]}
    ]
})";

TEST(NormalsIntegrator, MatchesTheAnalyticSphereAndPlaneNormals) {
    test::SceneJob scene = test::scene_from_json(kSphereAndPlane);
    scene.settings.method = Method::kNormals;
    scene.settings.filter = PixelFilter::kPoint;  // through the pixel centres
    Image image = render(scene, 1, nullptr);
    CameraRays rays(scene.camera, 64, 48);
    int sphere_pixels = 0, plane_pixels = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            // Analytic: solve |e + t d|² = 1 for the sphere, then the plane y = −1.
            float b = glm::dot(r.origin, r.direction);
            float disc = b * b - (glm::dot(r.origin, r.origin) - 1.0f);
            Vec3 expected(0.0f);
            if (disc >= 0.0f) {
                float t = -b - std::sqrt(disc);
                expected = r.at(t);
                ++sphere_pixels;
            } else if (r.direction.y < 0.0f) {
                expected = Vec3(0, 1, 0);
                ++plane_pixels;
            }
            Vec3 got = image.at(x, y);
            EXPECT_NEAR(got.x, expected.x, 1e-4f) << x << "," << y;
            EXPECT_NEAR(got.y, expected.y, 1e-4f) << x << "," << y;
            EXPECT_NEAR(got.z, expected.z, 1e-4f) << x << "," << y;
        }
    EXPECT_GT(sphere_pixels, 100);
    EXPECT_GT(plane_pixels, 100);
}

TEST(DepthIntegrator, IsTheDistanceAlongTheRay) {
    test::SceneJob scene = test::scene_from_json(kSphereAndPlane);
    scene.settings.method = Method::kDepth;
    scene.settings.filter = PixelFilter::kPoint;
    Image image = render(scene, 1, nullptr);
    EXPECT_EQ(image.content, ImageContent::kDepth);
    CameraRays rays(scene.camera, 64, 48);
    // The centre ray hits the sphere's front at distance 5 − 1.
    EXPECT_NEAR(image.at(32, 24).x, 4.0f, 2e-3f);
    // A ray below the sphere hits the floor where e.y + t·d.y = −1.
    Ray r = rays.generate(Vec2(32.5f, 47.5f));
    ASSERT_LT(r.direction.y, 0.0f);
    float t = (-1.0f - r.origin.y) / r.direction.y;
    EXPECT_NEAR(image.at(32, 47).x, t, 1e-3f * t);
    // Above the horizon nothing is hit.
    EXPECT_EQ(image.at(0, 0).x, 0.0f);
}

TEST(Renderer, IdenticalForOneAndTwoThreads) {
    test::SceneJob scene = test::scene_from_json(kSphereAndPlane);
    scene.settings.samples_per_pixel = 5;  // jittered samples, so the RNG streams matter
    Image one = render(scene, 1, nullptr);
    Image two = render(scene, 2, nullptr);
    ASSERT_EQ(one.pixels.size(), two.pixels.size());
    EXPECT_EQ(0,
              std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color)));
}

TEST(Renderer, SeedChangesJitteredSamples) {
    test::SceneJob scene = test::scene_from_json(kSphereAndPlane);
    scene.settings.samples_per_pixel = 4;
    Image a = render(scene, 0, nullptr);
    scene.settings.seed = 99;
    Image b = render(scene, 0, nullptr);
    EXPECT_NE(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)));
}

TEST(Renderer, RefusesImagesThatCannotFitInMemory) {
    std::string error = test::input_error_of([] { check_image_fits(65536, 65536, 1); });
    EXPECT_NE(error.find("memory"), std::string::npos) << error;
    EXPECT_NE(test::input_error_of([] { check_image_fits(0, 10, 1); }), "");
    EXPECT_NE(test::input_error_of([] { check_image_fits(10, 10, 0); }), "");
}

TEST(Integrator, UnknownNameListsTheKnownOnes) {
    std::string error = test::input_error_of(
        [] { test::scene_from_json(R"({"render": {"integrator": "pathh"}})"); });
    EXPECT_NE(
        error.find("test.json:/render/integrator: unknown integrator 'pathh' (available: "
                   "normals, depth, raycast, whitted, raster, path, light, mlt, radiosity, ao)"),
        std::string::npos)
        << error;
}

}  // namespace
}  // namespace glint
