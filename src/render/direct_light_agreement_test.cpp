#include <gtest/gtest.h>

#include "support/physical_test_scenes.h"
#include "support/test_support.h"

// The classic integrators (raster, raycast) and `path` shade metallic-roughness materials with
// the same BRDF: on spheres of metal and of plastic lit directly by a point light or an area
// light, their images agree.

namespace glint {
namespace {

test::SceneJob spheres(const std::string& light, const std::string& integrator, int spp) {
    test::SceneJob job =
        test::scene_from_json(R"({
        "render": {"width": 64, "height": 48, "spp": )" +
                              std::to_string(spp) + R"(, "integrator": ")" + integrator +
                              R"(", "max_depth": 1, "light_samples": 16},
        "camera": {"eye": [0, 0.5, 5], "look_at": [0, 0, 0], "fov": 40},
        "materials": {
            "copper": {"base_color": [0.95, 0.64, 0.54], "metallic": 1, "roughness": 0.35},
            "plastic": {"base_color": [0.2, 0.4, 0.8], "metallic": 0, "roughness": 0.5},
            "lamp": {"base_color": [0, 0, 0], "emission": [20, 20, 20]}
        },
        )" + light + R"(
        "objects": [
            {"type": "sphere", "center": [-1.1, 0, 0], "radius": 1, "material": "copper"},
            {"type": "sphere", "center": [1.1, 0, 0], "radius": 1, "material": "plastic"}
            )" +
                              (light.find("lights") == std::string::npos
                                   ? R"(, {"type": "polygon", "material": "lamp", "vertices":
                            [[-0.5, 3, -0.5], [0.5, 3, -0.5], [0.5, 3, 0.5], [-0.5, 3, 0.5]]})"
                                   : "") +
                              R"(]})");
    return job;
}

double mean(const Image& image, int c) { return test::channel_stats(image, c).mean; }

TEST(DirectLightAgreement, PointLightOnMetalAndPlasticInRasterRaycastAndPath) {
    const std::string light =
        R"("lights": [{"type": "point", "position": [2, 3, 3], "intensity": 8}],)";
    const Image path = test::render(spheres(light, "path", 64), 0, nullptr);
    for (const char* integrator : {"raster", "raycast"}) {
        SCOPED_TRACE(integrator);
        const Image other = test::render(spheres(light, integrator, 16), 0, nullptr);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(mean(other, c), mean(path, c), 0.02 * mean(path, c));
    }
}

TEST(DirectLightAgreement, AreaLightOnMetalAndPlasticInRaycastAndPath) {
    const Image path = test::render(spheres("", "path", 256), 0, nullptr);
    const Image raycast = test::render(spheres("", "raycast", 16), 0, nullptr);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(raycast, c), mean(path, c), 0.03 * mean(path, c));
}

}  // namespace
}  // namespace glint
