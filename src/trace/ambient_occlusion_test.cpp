#include <gtest/gtest.h>

#include <cmath>

#include "io/default_scene.h"
#include "support/test_support.h"

// The `ao` integrator against its closed form, and the rasterizer's screen-space ambient
// occlusion against the `ao` integrator.

namespace glint {
namespace {

// A floor seen from straight above (orthographic: pixel column ↔ distance d from a tall wall
// standing edge-on along x = 0). A cosine-weighted direction is Malley's uniform point (x, z) on
// the unit disc lifted to the hemisphere, and it meets the wall within R exactly when
// x < −d / R: the unoccluded share is 1 − (acos c − c √(1 − c²)) / π with c = d / R.
TEST(AmbientOcclusion, FloorBesideAWallIsTheClosedForm) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 16, "integrator": "ao", "spp": 256, "ao_radius": 1},
        "camera": {"eye": [1, 5, 0], "look_at": [1, 0, 0], "up": [0, 0, -1],
                   "projection": "orthographic", "ortho_height": 0.5},
        "objects": [
            {"type": "polygon", "vertices": [[0, 0, 20], [20, 0, 20], [20, 0, -20], [0, 0, -20]]},
            {"type": "polygon", "vertices": [[0, 0, -20], [0, 0, 20], [0, 20, 20], [0, 20, -20]]}]})");
    const Image image = test::render(scene, 0, nullptr);
    // Columns span x ∈ [0, 2] (the view is 2 wide at aspect 4).
    int compared = 0;
    for (int x = 0; x < image.width; ++x) {
        const double d = 2.0 * (x + 0.5) / image.width;
        double mean = 0.0;
        for (int y = 0; y < image.height; ++y) mean += image.at(x, y).x;
        mean /= image.height;
        const double c = std::min(1.0, d);
        const double expected = 1.0 - (std::acos(c) - c * std::sqrt(1.0 - c * c)) / kPi;
        EXPECT_NEAR(mean, expected, 0.02) << "d = " << d;
        ++compared;
    }
    EXPECT_EQ(compared, 64);
}

// The Cornell box: SSAO (`raster --shading ao`) follows the traced reference, pixel by pixel
// (measured at 128²: correlation 0.92, mean 0.04 darker).
TEST(AmbientOcclusion, ScreenSpaceFollowsTheRayTracedReference) {
    test::SceneJob scene = test::scene_from_json(kDefaultSceneJson);
    scene.settings.width = scene.settings.height = 128;
    scene.settings.method = Method::kAo;
    scene.settings.samples_per_pixel = 64;
    const Image traced = test::render(scene, 0, nullptr);
    scene.settings.method = Method::kRaster;
    scene.settings.shading = RasterShading::kAo;
    scene.settings.samples_per_pixel = 1;
    const Image drawn = test::render(scene, 0, nullptr);
    double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
    const double n = double(traced.pixels.size());
    for (size_t i = 0; i < traced.pixels.size(); ++i) {
        mx += traced.pixels[i].x;
        my += drawn.pixels[i].x;
    }
    mx /= n;
    my /= n;
    for (size_t i = 0; i < traced.pixels.size(); ++i) {
        const double a = traced.pixels[i].x - mx, b = drawn.pixels[i].x - my;
        sxx += a * a;
        syy += b * b;
        sxy += a * b;
    }
    const double correlation = sxy / std::sqrt(sxx * syy);
    RecordProperty("correlation", std::to_string(correlation));
    RecordProperty("mean_difference", std::to_string(my - mx));
    EXPECT_GT(correlation, 0.85);
    EXPECT_NEAR(my, mx, 0.07);
}

}  // namespace
}  // namespace glint
