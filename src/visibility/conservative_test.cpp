#include <gtest/gtest.h>

#include <cstring>

#include "core/rng.h"
#include "raster/raster_renderer.h"
#include "support/level_cameras.h"
#include "support/test_support.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"

// Culling is conservative: for hundreds of random cameras in generated levels — inside rooms,
// in doorways, exactly on portal planes, outdoors, behind the buildings looking through them —
// the rasterized image with culling equals the image without, pixel for pixel; and fog culling
// removes only what the fog hides completely.

namespace glint {
namespace {

struct Frames {
    test::SceneJob scene;
    RasterRenderer renderer;
    VisibilityCuller culler;

    explicit Frames(test::SceneJob s)
        : scene(std::move(s)),
          renderer(scene, scene.settings.raster()),
          culler(scene, renderer.triangle_counts()) {}

    Image frame(const Camera& camera, CullLevel level) {
        const auto& draw =
            culler.cull(camera, float(scene.settings.width) / float(scene.settings.height), level);
        return renderer.render(camera, RasterShading::kPhong, &draw);
    }
};

test::SceneJob level_scene(int rooms, uint64_t seed, bool fog) {
    nlohmann::ordered_json json = generate_level(rooms, seed);
    json["render"]["width"] = 48;
    json["render"]["height"] = 32;
    if (fog) {  // near enough that rooms deep in the building lie beyond it
        json["fog"]["start"] = 5;
        json["fog"]["end"] = 35;
    } else {
        json.erase("fog");
    }
    return test::scene_from_json(json.dump());
}

TEST(Conservative, CullingNeverHidesAVisiblePixel) {
    for (auto [rooms, seed] : {std::pair{12, 1ull}, std::pair{30, 7ull}}) {
        Frames frames(level_scene(rooms, seed, false));
        Rng rng(seed, 3);
        int culled_something = 0;
        for (int i = 0; i < 150; ++i) {
            Camera camera = test::random_level_camera(frames.scene, rng, i % 5);
            Image all = frames.frame(camera, CullLevel::kOccluders);
            CullStats stats;
            frames.culler.cull(camera, 1.5f, CullLevel::kOccluders, &stats);
            culled_something += stats.objects_drawn < frames.scene.instances.size();
            Image none = frames.frame(camera, CullLevel::kNone);
            ASSERT_EQ(0, std::memcmp(all.pixels.data(), none.pixels.data(),
                                     all.pixels.size() * sizeof(Color)))
                << rooms << " rooms, camera " << i << " (kind " << i % 5 << ") at "
                << camera.eye().x << ", " << camera.eye().y << ", " << camera.eye().z;
        }
        EXPECT_GT(culled_something, 100);  // the test exercises culling
    }
}

TEST(Conservative, FogCullingRemovesOnlyWhatTheFogHides) {
    Frames frames(level_scene(12, 2, true));
    Rng rng(2, 5);
    uint64_t fog_culled = 0;
    for (int i = 0; i < 60; ++i) {
        Camera camera = test::random_level_camera(frames.scene, rng, 3 + i % 2);
        CullStats stats;
        frames.culler.cull(camera, 1.5f, CullLevel::kAll, &stats);
        fog_culled += stats.fog.objects_culled;
        Image all = frames.frame(camera, CullLevel::kAll);
        Image none = frames.frame(camera, CullLevel::kNone);
        for (size_t p = 0; p < all.pixels.size(); ++p)
            ASSERT_LE(max_component(glm::abs(all.pixels[p] - none.pixels[p])), 1.0f / 512.0f)
                << "camera " << i << ", pixel " << p;
    }
    EXPECT_GT(fog_culled, 0u);
}

// Issue 16, defect 5: exp fog over a black, unfogged background culled a wall 200 m away that
// shows as fog colour, so the background showed instead (8,792 pixels changed by 0.6).
TEST(Conservative, FogCullsNothingInFrontOfABackgroundOfAnotherColour) {
    const char* scene = R"({"render": {"integrator": "raster", "width": 64, "height": 48,
                   "background": [0, 0, 0]},
        "camera": {"eye": [0, 1, 0], "look_at": [0, 1, -1], "fov": 60},
        "fog": {"mode": "exp", "density": 0.05, "color": [0.6, 0.6, 0.6]},
        "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"type": "box", "min": [-400, -300, -201], "max": [400, 300, -200]}]})";
    Frames frames(test::scene_from_json(scene));
    const Camera& camera = frames.scene.camera;
    CullStats stats;
    frames.culler.cull(camera, 64.0f / 48.0f, CullLevel::kAll, &stats);
    EXPECT_EQ(stats.fog.objects_culled, 0u);
    const Image all = frames.frame(camera, CullLevel::kAll);
    EXPECT_EQ(all.pixels, frames.frame(camera, CullLevel::kNone).pixels);
    EXPECT_NEAR(all.pixels[0].x, 0.6f, 1e-3f) << "the wall shows as fog";

    // The same fog over a background of its own colour may cull the wall: it shows the same.
    frames.scene.background = Color(0.6f);
    Frames matching(frames.scene);
    matching.culler.cull(camera, 64.0f / 48.0f, CullLevel::kAll, &stats);
    EXPECT_EQ(stats.fog.objects_culled, 1u);
    const Image culled = matching.frame(camera, CullLevel::kAll);
    const Image drawn = matching.frame(camera, CullLevel::kNone);
    for (size_t p = 0; p < culled.pixels.size(); ++p)
        ASSERT_LE(max_component(glm::abs(culled.pixels[p] - drawn.pixels[p])), 1.0f / 512.0f);
}

}  // namespace
}  // namespace glint
