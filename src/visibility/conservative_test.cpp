#include <gtest/gtest.h>

#include <cstring>

#include "core/rng.h"
#include "support/culled_frames.h"
#include "support/level_cameras.h"
#include "visibility/level_generator.h"

// Culling is conservative: for over a thousand random cameras in generated levels of several
// sizes and seeds — inside rooms, in doorways and on their planes, outdoors all around the
// buildings, behind the outdoor block, above the roofs, below the ground, looking anywhere —
// and with the levels scaled to 1e-3 and 1e3 and moved 1e5 from the origin, the rasterized
// image with culling equals the image without, pixel for pixel; and fog culling removes only
// what the fog hides completely.

namespace glint {
namespace {

using Frames = test::CulledFrames;

test::SceneJob level_scene(int rooms, uint64_t seed, bool fog, float scale = 1.0f,
                           Vec3 offset = Vec3(0.0f)) {
    nlohmann::ordered_json json = generate_level(rooms, seed);
    json["render"]["width"] = 48;
    json["render"]["height"] = 32;
    if (fog) {  // near enough that rooms deep in the building lie beyond it
        json["fog"]["start"] = 5;
        json["fog"]["end"] = 35;
    } else {
        json.erase("fog");
    }
    return test::scene_from_json(test::placed_level(json, scale, offset).dump());
}

struct LevelCase {
    int rooms;
    uint64_t seed;
    float scale;
    Vec3 offset;
    int cameras;
};

TEST(Conservative, CullingNeverHidesAVisiblePixel) {
    const LevelCase cases[] = {
        {12, 1, 1.0f, Vec3(0.0f), 200},  {30, 7, 1.0f, Vec3(0.0f), 200},
        {100, 3, 1.0f, Vec3(0.0f), 200}, {30, 11, 1e-3f, Vec3(0.0f), 150},
        {30, 13, 1e3f, Vec3(0.0f), 150}, {30, 17, 1.0f, Vec3(1e5f, 0.0f, 1e5f), 150},
    };
    int cameras = 0;
    uint64_t depth_culled = 0;  // by the occlusion buffer, over all the cameras
    for (const LevelCase& c : cases) {
        // The cameras are drawn in the level as generated, then placed with it.
        const test::SceneJob unit = level_scene(c.rooms, c.seed, false);
        Frames frames(level_scene(c.rooms, c.seed, false, c.scale, c.offset));
        Rng rng(c.seed, 3);
        int culled_something = 0;
        for (int i = 0; i < c.cameras; ++i, ++cameras) {
            const Camera camera =
                test::placed_camera(test::random_level_camera(unit, rng, i), c.scale, c.offset);
            CullStats stats;
            Image all = frames.frame(camera, CullLevel::kAll, &stats);
            culled_something += stats.objects_drawn < frames.scene.instances.size();
            depth_culled += stats.depth.objects_culled;
            Image none = frames.frame(camera, CullLevel::kNone);
            ASSERT_EQ(0, std::memcmp(all.pixels.data(), none.pixels.data(),
                                     all.pixels.size() * sizeof(Color)))
                << c.rooms << " rooms, seed " << c.seed << ", scale " << c.scale << ", offset "
                << c.offset.x << ": camera " << i << " (kind " << i % test::kLevelCameraKinds
                << ") at " << camera.eye().x << ", " << camera.eye().y << ", " << camera.eye().z;
        }
        EXPECT_GT(culled_something, c.cameras / 2) << c.rooms << " rooms, scale " << c.scale;
    }
    EXPECT_GE(cameras, 1000);
    EXPECT_GT(depth_culled, 1000u);
}

TEST(Conservative, FogCullingRemovesOnlyWhatTheFogHides) {
    Frames frames(level_scene(12, 2, true));
    Rng rng(2, 5);
    uint64_t fog_culled = 0;
    for (int i = 0; i < 60; ++i) {
        Camera camera = test::random_level_camera(frames.scene, rng, 3 + i % 2);
        CullStats stats;
        frames.culler.cull(camera, frames.aspect(), CullLevel::kAll, &stats);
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
// A wall 200 m away under exp fog that hides it completely, over a black background.
constexpr const char* kWallInFog = R"({"render": {"integrator": "raster", "width": 64,
        "height": 48, "background": [0, 0, 0]},
    "camera": {"eye": [0, 1, 0], "look_at": [0, 1, -1], "fov": 60},
    "fog": {"mode": "exp", "density": 0.05, "color": [0.6, 0.6, 0.6]},
    "lights": [{"type": "directional", "direction": [0, -1, 0]}],
    "objects": [{"type": "box", "min": [-400, -300, -201], "max": [400, 300, -200]}]})";

TEST(Conservative, FogCullsNothingInFrontOfABackgroundOfAnotherColour) {
    Frames frames(test::scene_from_json(kWallInFog));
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

// Height fog over the distance fog: the wall beyond the distance fog's horizon shows as the fog
// colour with height fog over it, at its own distance, not as the background does.
TEST(Conservative, FogCullsNothingUnderHeightFog) {
    test::SceneJob scene = test::scene_from_json(kWallInFog);
    scene.background = scene.fog.color;
    scene.fog.apply_to_background = true;
    scene.fog.height.enabled = true;
    scene.fog.height.layers[0] = {0.002f, 0.05f, 0.0f};
    scene.fog.height.inscattering = Color(0.1f, 0.3f, 0.9f);
    Frames frames(scene);
    CullStats stats;
    frames.culler.cull(scene.camera, frames.aspect(), CullLevel::kAll, &stats);
    EXPECT_EQ(stats.fog.objects_culled, 0u);
    EXPECT_EQ(frames.frame(scene.camera, CullLevel::kAll).pixels,
              frames.frame(scene.camera, CullLevel::kNone).pixels);
}

}  // namespace
}  // namespace glint
