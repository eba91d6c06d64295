#include "raster/area_light_shading.h"

#include <gtest/gtest.h>

#include <string>

#include "io/default_scene.h"
#include "support/test_support.h"

// The rasterizer's area lights against the ray tracer's: the diffuse reflection of polygonal
// emitters in closed form, and their shadows from a map at the light's centre.

namespace glint {
namespace {

// Sums of r + g + b over a grid of n × n regions, row by row.
std::vector<double> region_sums(const Image& image, int n) {
    std::vector<double> sums(size_t(n) * size_t(n), 0.0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Color c = image.at(x, y);
            sums[size_t(y * n / image.height) * size_t(n) + size_t(x * n / image.width)] +=
                double(c.x) + double(c.y) + double(c.z);
        }
    return sums;
}

// The largest relative difference of a region that the reference lights.
double worst_region(const Image& reference, const Image& image, int n) {
    const std::vector<double> a = region_sums(reference, n), b = region_sums(image, n);
    double worst = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i] > 0.0) worst = std::max(worst, std::abs(b[i] - a[i]) / a[i]);
    return worst;
}

double mean(const Image& image) {
    const std::vector<double> sums = region_sums(image, 1);
    return sums[0] / double(image.pixels.size());
}

// A floor and a wall tilted towards a square lamp above and a triangle lamp beside them (both
// out of view, where edge pixels would weigh), nothing in between: the closed form is the
// irradiance the ray tracer estimates.
TEST(RasterAreaLights, UnshadowedDiffuseLightIsTheRayTracers) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 96, "height": 72, "integrator": "raster", "filter": "point",
                   "spp": 64, "light_samples": 16},
        "camera": {"eye": [0, 1.5, 5], "look_at": [0, 0, 0], "fov": 40},
        "materials": {"white": {"diffuse": [0.8, 0.8, 0.8]}, "red": {"diffuse": [0.8, 0.2, 0.1]},
                      "lamp": {"diffuse": [0, 0, 0], "emission": [6, 6, 5]},
                      "lamp2": {"diffuse": [0, 0, 0], "emission": [2, 4, 8]}},
        "objects": [
            {"type": "polygon", "material": "white",
             "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]},
            {"type": "polygon", "material": "red",
             "vertices": [[-3, 0, -2], [3, 0, -2], [3, 3, -3], [-3, 3, -3]]},
            {"type": "polygon", "material": "lamp",
             "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]},
            {"type": "polygon", "material": "lamp2",
             "vertices": [[3, 0.2, 1], [3, 1.5, 0], [3, 0.2, -1]]}]})");
    scene.settings.method = Method::kRaycast;
    const Image traced = test::render(scene, 0, nullptr);
    // Both through the pixels' centres.
    scene.settings.method = Method::kRaster;
    scene.settings.samples_per_pixel = 1;
    const Image drawn = test::render(scene, 0, nullptr);
    EXPECT_NEAR(mean(drawn), mean(traced), 0.005 * mean(traced));
    EXPECT_LT(worst_region(traced, drawn, 6), 0.01);
}

// The Cornell box (the default scene), lit only by its ceiling lamp: black in raster before
// area lights; with soft shadows its mean is the ray tracer's within 1 %, and its regions within
// what percentage-closer soft shadows give (4.5 % measured on a 4 × 4 grid).
TEST(RasterAreaLights, TheCornellBoxIsLitWithSoftShadows) {
    test::SceneJob scene = test::scene_from_json(kDefaultSceneJson);
    scene.settings.width = scene.settings.height = 128;
    scene.settings.filter = PixelFilter::kPoint;
    scene.settings.samples_per_pixel = 32;
    scene.settings.method = Method::kRaycast;
    const Image traced = test::render(scene, 0, nullptr);
    scene.settings.method = Method::kRaster;
    scene.settings.samples_per_pixel = 1;
    scene.settings.shadows = ShadowFilter::kPcf;
    const Image drawn = test::render(scene, 0, nullptr);
    EXPECT_NEAR(mean(drawn), mean(traced), 0.01 * mean(traced));
    EXPECT_LT(worst_region(traced, drawn, 4), 0.06);
    // Unshadowed, the floor under the spheres is far too bright.
    scene.settings.shadows = ShadowFilter::kOff;
    EXPECT_GT(worst_region(traced, test::render(scene, 0, nullptr), 4), 0.1);
}

}  // namespace
}  // namespace glint
