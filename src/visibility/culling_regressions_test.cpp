#include <gtest/gtest.h>

#include "support/culled_frames.h"
#include "support/level_cameras.h"
#include "visibility/level_generator.h"

// Issue 16's reproductions, each a camera that once made the culled frame differ from the
// unculled one (160×90, culling `all`).

namespace glint {
namespace {

using Frames = test::CulledFrames;

nlohmann::ordered_json level_json(int rooms, uint64_t seed) {
    nlohmann::ordered_json json = generate_level(rooms, seed);
    json["render"]["width"] = 160;
    json["render"]["height"] = 90;
    return json;
}

Camera camera(Vec3 eye, Vec3 at, float fov, float near = 0.01f) {
    Camera c = Camera::look_at(eye, at, Vec3(0, 1, 0), fov);
    c.near_clip = near;
    return c;
}

// Defect 1: the footprint cells without a room belonged to no zone, so the walls beside them
// were only in rooms the outdoors does not see into (99 pixels, up to 147/255).
TEST(CullingRegressions, WallsBesideEmptyFootprintCellsShowFromOutdoors) {
    Frames frames(test::scene_from_json(level_json(10, 1).dump()));
    EXPECT_EQ(frames.pixels_changed(camera({30, 1.7f, 16}, {15, 1.5f, 12}, 60), CullLevel::kAll),
              0u);
}

// Defect 2: the far plane, extracted in float from a clip matrix with far/near 1e8,
// degenerated and clipped the portals away (649 pixels).
TEST(CullingRegressions, ANearPlaneOf1em4KeepsItsPortals) {
    Frames frames(test::scene_from_json(level_json(10, 1).dump()));
    EXPECT_EQ(frames.pixels_changed(camera({3, 1.5f, 2}, {9, 1.2f, 3}, 45, 1e-4f), CullLevel::kAll),
              0u);
}

// Defect 3: the portal tolerance was 1e-5 of the scene's diagonal, 2.8 m with a 200 km ground
// slab, so a portal 2.5 m from the eye's plane counted as seen edge-on and hid the room behind.
TEST(CullingRegressions, AHugeSlabDoesNotWidenThePortalTolerance) {
    const char* scene = R"({"render": {"integrator": "raster", "width": 160, "height": 90},
        "camera": {"eye": [8, 1.5, -2.5], "look_at": [3, 1.2, 0.5], "fov": 60},
        "lights": [{"type": "directional", "direction": [0.3, -1, 0.2]}],
        "materials": {"red": {"base_color": [1, 0, 0]}},
        "objects": [
            {"type": "box", "min": [-100000, -2, -100000], "max": [100000, -1.5, 100000]},
            {"type": "box", "min": [0, 0, -0.1], "max": [2.4, 3, 0.1]},
            {"type": "box", "min": [3.6, 0, -0.1], "max": [6, 3, 0.1]},
            {"type": "box", "min": [2.4, 2.2, -0.1], "max": [3.6, 3, 0.1]},
            {"type": "box", "min": [0.2, 0, 0.5], "max": [2, 2, 1.5], "material": "red"}],
        "zones": [{"name": "inside", "boxes": [{"min": [0, 0, 0], "max": [6, 3, 6]}]},
                  {"name": "outside", "boxes": [{"min": [-100, -1, -100], "max": [100, 50, 0]}]}],
        "portals": [{"name": "door", "zones": ["outside", "inside"],
                     "vertices": [[2.4, 0, 0], [3.6, 0, 0], [3.6, 2.2, 0], [2.4, 2.2, 0]]}]})";
    Frames frames(test::scene_from_json(scene));
    CullStats stats;
    frames.culler.cull(frames.scene.camera, frames.aspect(), CullLevel::kAll, &stats);
    EXPECT_EQ(stats.portals_traversed, 1u);
    const size_t red = 4;  // the box inside, seen through the door
    EXPECT_EQ(frames.culler.cull(frames.scene.camera, frames.aspect(), CullLevel::kAll)[red], 1);
    EXPECT_EQ(frames.pixels_changed(frames.scene.camera, CullLevel::kAll), 0u);
}

// Defect 4: far from the origin the culling geometry lost its precision (and the level's
// anti-portals did not even load: their float Newell normal cancelled to zero).
TEST(CullingRegressions, ALevel1e5FromTheOriginCullsExactly) {
    const Vec3 offset(1e5f, 0.0f, 1e5f);
    Frames frames(test::scene_from_json(test::placed_level(level_json(3, 1), 1.0f, offset).dump()));
    EXPECT_EQ(frames.pixels_changed(camera({100006, 1.5f, 100011.5f}, {100003, 1, 100000.5f}, 45),
                                    CullLevel::kAll),
              0u);
    // And the culling still culls there.
    CullStats stats;
    frames.culler.cull(camera(Vec3(3, 1.5f, 3) + offset, Vec3(9, 1.5f, 3) + offset, 45),
                       frames.aspect(), CullLevel::kAll, &stats);
    EXPECT_TRUE(stats.camera_in_zone);
    EXPECT_LT(stats.objects_drawn, frames.scene.instances.size());
}

// Defect 6: an eye nearer a zero-thickness wall than the near plane's corners sees behind it
// where the near plane cuts it away; the wall's anti-portal hid that (2,100–5,300 pixels).
TEST(CullingRegressions, AnOccluderTheNearPlaneCutsIsNotUsed) {
    const char* scene = R"({"render": {"integrator": "raster", "width": 160, "height": 90,
                    "background": [0.2, 0.3, 0.4]},
        "camera": {"eye": [5.995, 1.5, 1], "look_at": [9, 1.5, 4], "fov": 60},
        "lights": [{"type": "directional", "direction": [1, -1, 0.3]}],
        "objects": [
            {"type": "polygon", "vertices": [[6, 0, -5], [6, 0, 5], [6, 3, 5], [6, 3, -5]]},
            {"type": "box", "min": [8, 0, -1], "max": [9, 2, 3]}],
        "anti_portals": [{"name": "wall",
                          "vertices": [[6, 0, -5], [6, 0, 5], [6, 3, 5], [6, 3, -5]]}]})";
    Frames frames(test::scene_from_json(scene));
    for (Vec3 at : {Vec3(9, 1.5f, 4), Vec3(9, 1.5f, 8), Vec3(7, 1.5f, -3)})
        EXPECT_EQ(frames.pixels_changed(camera({5.995f, 1.5f, 1}, at, 60), CullLevel::kAll), 0u)
            << "looking at " << at.x << ", " << at.z;
    // From farther away the wall is whole, and its anti-portal hides the box.
    CullStats stats;
    frames.culler.cull(camera({4, 1.5f, 1}, {9, 1.5f, 1}, 60), frames.aspect(), CullLevel::kAll,
                       &stats);
    EXPECT_EQ(stats.occluders.objects_culled, 1u);
}

}  // namespace
}  // namespace glint
