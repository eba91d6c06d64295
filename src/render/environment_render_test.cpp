#include <gtest/gtest.h>

#include <cmath>

#include "shading/environment_light.h"
#include "support/physical_test_scenes.h"
#include "support/test_support.h"

// The environment map in every kind of renderer: the white furnace in `path`, the rasterizer's
// image-based lighting against `path` on a diffuse sphere, and mirror reflections of the map in
// `whitted` and `raster`, which land where the map's convention says.

namespace glint {
namespace {

using test::SceneJob;

// A map whose colour tells where on it one is: red grows with u, green with v, and a bright
// blob (a soft sun) above the horizon towards +x and −z.
Texture telling_map(int width) {
    Texture map;
    map.width = width;
    map.height = width / 2;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            float u = (float(x) + 0.5f) / float(map.width),
                  v = (float(y) + 0.5f) / float(map.height);
            float blob = std::exp(
                -(std::pow((u - 0.375f) / 0.05f, 2.0f) + std::pow((v - 0.3f) / 0.05f, 2.0f)));
            map.texels.emplace_back(Color(0.2f + u, 0.2f + v, 0.6f) + 20.0f * blob, 1.0f);
        }
    return map;
}

Texture constant_map(Color c) {
    Texture map;
    map.width = 16;
    map.height = 8;
    map.texels.assign(16 * 8, Vec4(c, 1.0f));
    return map;
}

SceneJob sphere_under(Texture map, const std::string& material, const std::string& integrator,
                      int size, int spp) {
    SceneJob job = test::scene_from_json(R"({
        "render": {"width": )" + std::to_string(size) +
                                         R"(, "height": )" + std::to_string(size) + R"(, "spp": )" +
                                         std::to_string(spp) + R"(, "integrator": ")" + integrator +
                                         R"(", "max_depth": 8},
        "camera": {"eye": [0, 0, 3.2], "look_at": [0, 0, 0], "fov": 45},
        "materials": {"m": )" + material +
                                         R"(},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
    job.textures.push_back(std::move(map));
    job.environment.map = int32_t(job.textures.size() - 1);
    return job;
}

// The mean of the pixels that see the sphere, for channel c (a mask from the depth method).
double sphere_mean(const Image& image, const Image& depth, int c) {
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (depth.pixels[i].x > 0.0f && std::isfinite(depth.pixels[i].x)) {
            sum += image.pixels[i][c];
            ++n;
        }
    return n ? sum / n : 0.0;
}

TEST(EnvironmentRender, WhiteFurnaceWithAConstantMapShowsTheMapEverywhere) {
    // A white Lambertian sphere under a map of constant radiance L reflects L: it vanishes, for
    // paths from the camera and for paths from the environment alike.
    const Color radiance(0.5f, 0.3f, 0.8f);
    for (auto [integrator, spp] : {std::pair{"path", 64}, std::pair{"light", 256}}) {
        SCOPED_TRACE(integrator);
        SceneJob job = sphere_under(constant_map(radiance), R"({"base_color": [1, 1, 1]})",
                                    integrator, 32, spp);
        Image image = test::render(job, 0, nullptr);
        for (int c = 0; c < 3; ++c) {
            test::Stats s = test::channel_stats(image, c);
            EXPECT_NEAR(s.mean, radiance[c], 4.0 * s.error + 1e-3) << c;
            EXPECT_LT(s.error, 0.01 * radiance[c]);
        }
    }
}

TEST(EnvironmentRender, RasterImageBasedLightingMatchesPathOnADiffuseSphere) {
    const std::string white = R"({"base_color": [0.8, 0.8, 0.8]})";
    SceneJob path = sphere_under(telling_map(128), white, "path", 48, 256);
    SceneJob raster = sphere_under(telling_map(128), white, "raster", 48, 1);
    SceneJob depth = sphere_under(telling_map(128), white, "depth", 48, 1);
    Image p = test::render(path, 0, nullptr), r = test::render(raster, 0, nullptr),
          d = test::render(depth, 0, nullptr);
    for (int c = 0; c < 3; ++c) {
        double expected = sphere_mean(p, d, c);
        EXPECT_NEAR(sphere_mean(r, d, c), expected, 0.02 * expected) << c;
    }
}

TEST(EnvironmentRender, MirrorsReflectTheMapWhereItsConventionSays) {
    // Straight back from the sphere's centre the camera's ray returns along +z, towards the
    // camera: the map there (u = 0.75, v = 0.5), at any rotation of 0.
    const Texture map = telling_map(256);
    Scene reference_scene;
    reference_scene.textures.push_back(map);
    reference_scene.environment.map = 0;
    const Color expected = EnvironmentLight(reference_scene).radiance(Vec3(0, 0, 1));
    for (const char* integrator : {"whitted", "raster"}) {
        SCOPED_TRACE(integrator);
        const std::string mirror =
            std::string(integrator) == "whitted"
                ? R"({"base_color": [0, 0, 0], "reflectivity": 1})"
                : R"({"base_color": [1, 1, 1], "metallic": 1, "roughness": 0})";
        SceneJob job = sphere_under(map, mirror, integrator, 33, 1);
        job.settings.filter = PixelFilter::kPoint;
        Image image = test::render(job, 0, nullptr);
        const Color centre = image.at(16, 16);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], expected[c], 0.03f * expected[c]) << c;
        // And the background pixel in the corner is the map along its own direction.
        EXPECT_GT(max_component(image.at(0, 0)), 0.1f);
    }
}

}  // namespace
}  // namespace glint
