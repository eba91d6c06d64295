#include "raster/shadow_maps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "raster/raster_renderer.h"
#include "render/renderer.h"
#include "support/test_support.h"

// Shadow maps are held to the ray tracer's shadow rays: the same scene lit by one light, drawn
// with hard shadow-mapped shadows and ray cast, gives the same pixels away from the shadows'
// edges (a shadow map moves an edge by up to a texel; the band of one pixel around the ray
// tracer's edges is left out).

namespace glint {
namespace {

// A floor with a box standing on it (its shadow must touch its base: no peter-panning) and a
// sphere, lit by `light` alone: whatever the light does not reach is black.
test::SceneJob floor_scene(const std::string& light, const std::string& shadows) {
    return test::scene_from_json(R"({
        "render": {"width": 160, "height": 120, "integrator": "raster", "filter": "point",
                   "shadows": ")" +
                                 shadows + R"("},
        "camera": {"eye": [0, 3, 6], "look_at": [0, 0.3, 0], "fov": 50},
        "materials": {"grey": {"diffuse": [0.7, 0.7, 0.7]}, "blue": {"diffuse": [0.2, 0.4, 0.8]}},
        "lights": [)" + light + R"(],
        "objects": [
            {"type": "polygon", "vertices": [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]],
             "material": "grey"},
            {"type": "box", "min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5], "material": "blue"},
            {"type": "sphere", "center": [-1.2, 0.6, 0.8], "radius": 0.6, "material": "blue"}]})");
}

struct Agreement {
    int compared = 0, same_side = 0, same_value = 0, shadowed = 0;
};

// Pixel by pixel, away from the traced image's shadow edges: whether both are dark (in shadow
// or facing away) or both lit, and whether they are within 2/255 of each other.
Agreement compare(const Image& traced, const Image& drawn) {
    auto dark = [](const Image& image, int x, int y) {
        const Color c = image.at(x, y);
        return c.x + c.y + c.z < 0.01f;
    };
    Agreement a;
    for (int y = 0; y < traced.height; ++y)
        for (int x = 0; x < traced.width; ++x) {
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < traced.width && ny < traced.height)
                        edge = edge || dark(traced, nx, ny) != dark(traced, x, y);
                }
            if (edge) continue;
            ++a.compared;
            a.shadowed += dark(traced, x, y);
            a.same_side += dark(traced, x, y) == dark(drawn, x, y);
            bool same = true;
            for (int c = 0; c < 3; ++c)
                same = same && std::abs(std::min(1.0f, traced.at(x, y)[c]) -
                                        std::min(1.0f, drawn.at(x, y)[c])) <= 2.0f / 255.0f;
            a.same_value += same;
        }
    return a;
}

const char* const kLights[] = {
    // A narrow spot: one perspective map.
    R"({"type": "spot", "position": [1.5, 3, 1], "direction": [-0.4, -1, -0.3],
        "outer_angle": 45, "intensity": 10})",
    // A spot wider than 60°: a cube.
    R"({"type": "spot", "position": [0.5, 2.5, 1.5], "direction": [-0.4, -1, -0.6],
        "outer_angle": 80, "intensity": 10})",
    // A point light above, and one low beside the box (long shadows over three cube faces).
    R"({"type": "point", "position": [1.5, 3, 1], "intensity": 10})",
    R"({"type": "point", "position": [3, 0.4, 1], "intensity": 10})",
    // Directional, steep and grazing (cascades).
    R"({"type": "directional", "direction": [-0.5, -1, -0.4], "intensity": 2})",
    R"({"type": "directional", "direction": [-1, -0.12, -0.3], "intensity": 2})"};

// The light's scene drawn with `filter` against the ray-traced one.
Agreement raster_against_raycast(const char* light, const char* filter) {
    test::SceneJob scene = floor_scene(light, filter);
    const Image drawn = test::render(scene, 0, nullptr);
    scene.settings.method = Method::kRaycast;
    return compare(test::render(scene, 0, nullptr), drawn);
}

TEST(ShadowMaps, HardShadowsAreTheRayTracersAwayFromEdgesForEveryLightType) {
    for (const char* light : kLights) {
        SCOPED_TRACE(light);
        const Agreement a = raster_against_raycast(light, "hard");
        EXPECT_GT(a.compared, 15000);
        EXPECT_GT(a.shadowed, 300);  // the scene does have shadows in view
        EXPECT_GE(a.same_side, 0.995 * a.compared);
        EXPECT_GE(a.same_value, 0.99 * a.compared);
    }
}

TEST(ShadowMaps, FilteredShadowsDifferOnlyAtTheirEdges) {
    for (const char* light : kLights) {
        SCOPED_TRACE(light);
        const Agreement a = raster_against_raycast(light, "pcf");
        EXPECT_GE(a.same_side, 0.995 * a.compared);
        EXPECT_GE(a.same_value, 0.98 * a.compared);
    }
}

// A floor with nothing on it, lit at grazing angles: shadow maps must not shadow it by itself
// (acne). Every pixel is the unshadowed one, bit for bit.
TEST(ShadowMaps, NoSurfaceShadowsItselfAtGrazingLight) {
    const char* lights[] = {
        R"({"type": "directional", "direction": [-1, -0.09, -0.2], "intensity": 2})",
        R"({"type": "point", "position": [0, 0.05, -3], "intensity": 10})",
        R"({"type": "spot", "position": [0, 0.3, -3.5], "direction": [0, -0.1, 1],
            "outer_angle": 40, "intensity": 10})"};
    for (const char* light : lights)
        for (const char* filter : {"hard", "pcf"}) {
            SCOPED_TRACE(std::string(light) + filter);
            auto scene = [&](const char* shadows) {
                return test::scene_from_json(R"({
                    "render": {"width": 120, "height": 90, "integrator": "raster",
                               "shadows": ")" +
                                             std::string(shadows) + R"("},
                    "camera": {"eye": [0, 2, 5], "look_at": [0, 0, 0], "fov": 60},
                    "lights": [)" + std::string(light) +
                                             R"(],
                    "objects": [{"type": "polygon", "vertices": [[-4, 0, 4], [4, 0, 4],
                                 [4, 0, -4], [-4, 0, -4]]}]})");
            };
            const Image shadowed = test::render(scene(filter), 0, nullptr);
            const Image unshadowed = test::render(scene("off"), 0, nullptr);
            int differ = 0;
            for (size_t i = 0; i < shadowed.pixels.size(); ++i)
                differ += shadowed.pixels[i] != unshadowed.pixels[i];
            EXPECT_EQ(differ, 0);
        }
}

// Maps are drawn once and reused while nothing they depend on moves: another camera does not
// redraw a point light's cube, a moved caster does.
TEST(ShadowMaps, MapsAreReusedUntilACasterMoves) {
    test::SceneJob scene = floor_scene(kLights[2], "hard");
    RasterRenderer renderer(scene, scene.settings.raster());
    const Image first = renderer.render(scene.camera, RasterShading::kPhong);
    EXPECT_EQ(renderer.shadow_maps().views_drawn(), 6);
    const Image again = renderer.render(scene.camera, RasterShading::kPhong);
    EXPECT_EQ(renderer.shadow_maps().views_drawn(), 0);
    EXPECT_EQ(first.pixels, again.pixels);
    Camera elsewhere = Camera::look_at(Vec3(2, 2, 5), Vec3(0), Vec3(0, 1, 0), 50.0f);
    renderer.render(elsewhere, RasterShading::kPhong);
    EXPECT_EQ(renderer.shadow_maps().views_drawn(), 0);
    scene.instances[2].world_from_object = Transform::translate(Vec3(0.5f, 0.0f, 0.0f));
    const Image moved = renderer.render(scene.camera, RasterShading::kPhong);
    EXPECT_EQ(renderer.shadow_maps().views_drawn(), 6);
    EXPECT_NE(first.pixels, moved.pixels);
}

TEST(ShadowMaps, ShadowedFramesAreTheSameOnAnyThreadCount) {
    for (const char* light : {kLights[1], kLights[5]}) {
        test::SceneJob scene = floor_scene(light, "pcf");
        EXPECT_EQ(test::render(scene, 1, nullptr).pixels, test::render(scene, 2, nullptr).pixels);
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// Cascades move by whole texels: a camera moved sideways (its slices, so its cascades' squares,
// move by a fraction of a texel or many) leaves every point's shadow as it was, on a grid of
// points about half a texel apart across the box's shadow edge (unsnapped, 41 to 77 of them
// changed: the edge's staircase moved under them).
TEST(ShadowMaps, CascadesDoNotCrawlAsTheCameraMoves) {
    test::SceneJob scene = floor_scene(kLights[4], "hard");
    RasterRenderer renderer(scene, scene.settings.raster());
    auto shadows = [&](Vec3 eye) {
        const Camera camera = Camera::look_at(eye, eye + Vec3(0, -3, -6), Vec3(0, 1, 0), 50.0f);
        renderer.render(camera, RasterShading::kPhong);
        const Vec3 to_light = -glm::normalize(Vec3(-0.5f, -1.0f, -0.4f));
        std::vector<float> seen;
        // Across the edge x = −1 of the box's cast shadow (its top's far edge), away from
        // where the box stands.
        for (int i = 0; i < 400; ++i)
            for (int j = 0; j < 40; ++j)
                seen.push_back(renderer.shadow_maps().visibility(
                    0, Vec3(-1.4f + 0.002f * float(i), 0.0f, -0.8f + 0.02f * float(j)),
                    Vec3(0, 1, 0), to_light));
        return seen;
    };
    const std::vector<float> before = shadows(Vec3(0, 3, 6));
    int lit = 0;
    for (float v : before) lit += v == 1.0f;
    EXPECT_GT(lit, 1000);
    EXPECT_LT(lit, 15000);
    for (float dx : {0.0013f, 0.0171f, 0.25f}) {
        SCOPED_TRACE(dx);
        const std::vector<float> after = shadows(Vec3(dx, 3, 6));
        int differ = 0;
        for (size_t i = 0; i < before.size(); ++i) differ += before[i] != after[i];
        EXPECT_EQ(differ, 0);
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// Ten lamps, each a light of its own: only the four most powerful get a cube of maps (a
// Khronos lamp model with 245 such lights ran out of memory before, 23 GB).
TEST(ShadowMaps, OnlyTheMostPowerfulAreaLightsCastShadows) {
    std::string lamps;
    for (int i = 0; i < 10; ++i) {
        const float x = float(i) - 4.5f, y = 2.0f + 0.1f * float(i);
        lamps += R"(, {"type": "polygon", "material": {"diffuse": [0, 0, 0], "emission": [)" +
                 std::to_string(1 + i) + R"(, 1, 1]}, "vertices": [[)" + std::to_string(x) + ", " +
                 std::to_string(y) + ", -0.2], [" + std::to_string(x + 0.4f) + ", " +
                 std::to_string(y) + ", -0.2], [" + std::to_string(x + 0.4f) + ", " +
                 std::to_string(y) + ", 0.2], [" + std::to_string(x) + ", " + std::to_string(y) +
                 ", 0.2]]}";
    }
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 32, "height": 24, "integrator": "raster", "shadows": "pcf",
                   "shadow_map_size": 256},
        "objects": [{"type": "polygon", "vertices": [[-6, 0, 3], [6, 0, 3], [6, 0, -3], [-6, 0, -3]]})" +
                                                 lamps + "]}");
    RasterRenderer renderer(scene, scene.settings.raster());
    renderer.render(scene.camera, RasterShading::kPhong);
    EXPECT_EQ(renderer.shadow_maps().views_drawn(), int(6 * kMaxShadowedAreaLights));
}

TEST(ShadowMaps, MapsShrinkToStayWithinTheirBudget) {
    EXPECT_EQ(shadow_map_side(6, 2048), 2048);
    EXPECT_EQ(shadow_map_side(600, 2048), 512);  // a hundred point lights
    EXPECT_EQ(shadow_map_side(1000000, 2048), 64);
}

}  // namespace
}  // namespace glint
