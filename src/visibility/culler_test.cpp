#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <set>

#include "core/error.h"
#include "raster/raster_renderer.h"
#include "support/test_support.h"
#include "visibility/culler.h"
#include "visibility/debug_views.h"

// Exact visible-zone sets on small hand-made levels (an L-shaped corridor, a portal behind the
// camera, one seen edge-on, a shut door, an anti-portal hiding a portal, an occluder with a
// hole, a loop of rooms, a camera outside every zone, a camera standing in a doorway), objects
// spanning zones and moving through doors.

namespace glint {
namespace {

struct Level {
    test::SceneJob scene;
    std::unique_ptr<VisibilityCuller> culler;

    explicit Level(const std::string& json) : scene(test::scene_from_json(json)) {
        std::vector<uint32_t> triangles(scene.instances.size(), 12);
        culler = std::make_unique<VisibilityCuller>(scene, triangles);
    }

    // The names of the zones found visible from eye towards target (square image, 60°).
    std::set<std::string> zones_seen(Vec3 eye, Vec3 target, CullLevel level = CullLevel::kOccluders,
                                     float fov = 60.0f, CullStats* stats = nullptr) {
        Camera camera = Camera::look_at(eye, target, Vec3(0, 1, 0), fov);
        culler->cull(camera, 1.0f, level, stats);
        std::set<std::string> names;
        for (size_t z = 0; z < scene.level.zones.size(); ++z)
            if (culler->visible_zones()[z]) names.insert(scene.level.zones[z].name);
        return names;
    }
    std::vector<uint8_t> drawn(Vec3 eye, Vec3 target, CullLevel level = CullLevel::kOccluders) {
        Camera camera = Camera::look_at(eye, target, Vec3(0, 1, 0), 60.0f);
        return culler->cull(camera, 1.0f, level);
    }
};

using Names = std::set<std::string>;

// An L: corridor A along +x, B turning along +z from A's far end, C further on.
const char* kCorridor = R"({
    "zones": [{"name": "A", "boxes": [{"min": [0, 0, 0], "max": [10, 3, 2]}]},
              {"name": "B", "boxes": [{"min": [8, 0, 2], "max": [10, 3, 12]}]},
              {"name": "C", "boxes": [{"min": [8, 0, 12], "max": [10, 3, 20]}]}],
    "portals": [{"zones": ["A", "B"], "vertices": [[8, 0, 2], [10, 0, 2], [10, 3, 2], [8, 3, 2]]},
                {"zones": ["B", "C"], "vertices": [[8, 0, 12], [10, 0, 12], [10, 3, 12], [8, 3, 12]]}]})";

TEST(Visibility, LShapedCorridorShowsOnlyTheZonesInSight) {
    Level level(kCorridor);
    EXPECT_EQ(level.zones_seen(Vec3(1, 1.5f, 1), Vec3(10, 1.5f, 1)), Names({"A", "B"}));
    // From the corner, straight down B: C too.
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 1), Vec3(9, 1.5f, 20)), Names({"A", "B", "C"}));
}

TEST(Visibility, APortalBehindTheCameraShowsNothing) {
    Level level(kCorridor);
    EXPECT_EQ(level.zones_seen(Vec3(5, 1.5f, 1), Vec3(0, 1.5f, 1)), Names({"A"}));
}

TEST(Visibility, APortalSeenEdgeOnIsPassedThroughConservatively) {
    Level level(kCorridor);
    // The eye in the portal's plane (A's wall z = 2) beside it, looking along the wall: planes
    // through the eye and the portal's edges are degenerate, and within rounding of the plane
    // (a tenth of a metre 1e5 from the origin) slivers of B do show, so B counts as visible.
    EXPECT_EQ(level.zones_seen(Vec3(2, 1.5f, 2), Vec3(10, 1.5f, 2)), Names({"A", "B"}));
    // Looking away from the portal, along the wall, B stays out of the frustum.
    EXPECT_EQ(level.zones_seen(Vec3(2, 1.5f, 2), Vec3(-10, 1.5f, 2)), Names({"A"}));
    // A little off the plane the portal is a sliver, and B is seen through it.
    EXPECT_EQ(level.zones_seen(Vec3(2, 1.5f, 1.9f), Vec3(10, 1.5f, 2)), Names({"A", "B"}));
}

// Issue 16, defect 7: a portal with a repeated vertex was accepted and its plane's normal was
// NaN. A degenerate polygon is refused with its place; one whose first three vertices lie on a
// line (not degenerate) gets the plane of all its vertices.
TEST(Visibility, DegeneratePortalsAreRefusedAndCollinearStartsKeepTheirPlane) {
    const std::string zones =
        R"("zones": [{"name": "A", "boxes": [{"min": [0, 0, 0], "max": [10, 3, 2]}]},
              {"name": "B", "boxes": [{"min": [8, 0, 2], "max": [10, 3, 12]}]}],)";
    const auto error_of = [&](const std::string& vertices) {
        try {
            test::scene_from_json("{" + zones +
                                  R"("portals": [{"zones": ["A", "B"], "vertices": )" + vertices +
                                  "}]}");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(error_of("[[8, 0, 2], [8, 0, 2], [10, 0, 2], [10, 3, 2], [8, 3, 2]]")
                  .find("/portals/0/vertices/1: this vertex repeats the one before it"),
              std::string::npos);
    EXPECT_NE(error_of("[[8, 0, 2], [10, 0, 2], [10, 3, 2], [8, 3, 2], [8, 0, 2]]")
                  .find("/portals/0/vertices/0: this vertex repeats"),
              std::string::npos);
    EXPECT_NE(error_of("[[8, 0, 2], [9, 0, 2], [10, 0, 2]]").find("zero area"), std::string::npos);

    Level level("{" + zones + R"("portals": [{"zones": ["A", "B"], "vertices":
        [[8, 0, 2], [9, 0, 2], [10, 0, 2], [10, 3, 2], [8, 3, 2]]}]})");
    EXPECT_EQ(polygon_normal(level.scene.level.portals[0].vertices), Vec3(0, 0, 1));
    EXPECT_EQ(level.zones_seen(Vec3(1, 1.5f, 1), Vec3(10, 1.5f, 1)), Names({"A", "B"}));
}

TEST(Visibility, AShutDoorStopsTheWalk) {
    std::string json = kCorridor;
    json.replace(json.find("[8, 3, 2]]}"), std::string("[8, 3, 2]]}").size(),
                 "[8, 3, 2]], \"open\": false}");
    Level level(json);
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 1), Vec3(9, 1.5f, 20)), Names({"A"}));
    // Doors switch: opened between frames, the walk goes through.
    level.scene.level.portals[0].open = true;
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 1), Vec3(9, 1.5f, 20)), Names({"A", "B", "C"}));
}

TEST(Visibility, ACameraInTheDoorwayGoesThroughUnclipped) {
    Level level(kCorridor);
    // Exactly in the portal's plane, inside the opening: planes through the eye and the
    // portal's edges are degenerate; the walk must still see B and, down the corridor, C.
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 2), Vec3(9, 1.5f, 20)), Names({"A", "B", "C"}));
    // Just behind the plane, closer than the near plane's corners: the near plane would clip
    // the whole portal away.
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 1.995f), Vec3(9, 1.5f, 20)), Names({"A", "B", "C"}));
    // And looking back from B, just past the plane.
    EXPECT_EQ(level.zones_seen(Vec3(9, 1.5f, 2.001f), Vec3(9, 1.5f, -5)), Names({"A", "B"}));
}

TEST(Visibility, ACameraOutsideEveryZoneSeesEverything) {
    Level level(kCorridor);
    CullStats stats;
    EXPECT_EQ(level.zones_seen(Vec3(-5, 1.5f, -5), Vec3(0, 1.5f, 0), CullLevel::kOccluders, 60.0f,
                               &stats),
              Names({"A", "B", "C"}));
    EXPECT_FALSE(stats.camera_in_zone);
}

// A hall with a wall-sized anti-portal between the eye and the portal to B.
std::string hall(const std::string& holes) {
    return R"({
    "zones": [{"name": "hall", "boxes": [{"min": [0, 0, 0], "max": [20, 4, 10]}]},
              {"name": "B", "boxes": [{"min": [20, 0, 0], "max": [30, 4, 10]}]}],
    "portals": [{"zones": ["hall", "B"], "vertices": [[20, 0, 4], [20, 0, 6], [20, 3, 6], [20, 3, 4]]}],
    "anti_portals": [{"name": "screen", "vertices": [[10, 0, 1], [10, 0, 9], [10, 4, 9], [10, 4, 1]])" +
           holes + "}]}";
}

TEST(Visibility, AnAntiPortalHidesAPortal) {
    Level level(hall(""));
    const Vec3 eye(2, 1.5f, 5), target(20, 1.5f, 5);
    EXPECT_EQ(level.zones_seen(eye, target, CullLevel::kPortals), Names({"hall", "B"}));
    CullStats stats;
    EXPECT_EQ(level.zones_seen(eye, target, CullLevel::kOccluders, 60.0f, &stats), Names({"hall"}));
    EXPECT_EQ(stats.occluders_used, 1u);
}

// The few anti-portals a frame uses are the largest in view that the larger ones chosen do not
// already hide: of a wall, a smaller one behind it and one beside it, with room for two, the
// wall and the one beside it (the one behind hides nothing the wall does not).
TEST(Visibility, AnAntiPortalHiddenByALargerOneIsNotUsed) {
    const test::SceneJob scene = test::scene_from_json(R"({"anti_portals": [
        {"name": "wall", "vertices": [[10, 0, -4], [10, 0, 4], [10, 4, 4], [10, 4, -4]]},
        {"name": "behind", "vertices": [[12, 0, -3], [12, 0, 3], [12, 3, 3], [12, 3, -3]]},
        {"name": "beside", "vertices": [[10, 0, 5], [10, 0, 8], [10, 3, 8], [10, 3, 5]]}]})");
    VisibilityCuller culler(scene, {}, 2);
    culler.cull(Camera::look_at(Vec3(0, 1.5f, 0), Vec3(10, 1.5f, 0), Vec3(0, 1, 0), 90.0f), 1.0f,
                CullLevel::kOccluders);
    std::set<std::string> used;
    for (uint32_t a : culler.used_occluders()) used.insert(scene.level.anti_portals[a].name);
    EXPECT_EQ(used, Names({"wall", "beside"}));
}

TEST(Visibility, AnOccluderWithAHoleHidesOnlyWhatTheHoleDoesNotShow) {
    const Vec3 eye(2, 1.5f, 5), target(20, 1.5f, 5);
    // A hole in line with the portal: B is seen through it.
    Level through(hall(R"(, "holes": [[[10, 1, 4.5], [10, 1, 5.5], [10, 2, 5.5], [10, 2, 4.5]]])"));
    EXPECT_EQ(through.zones_seen(eye, target), Names({"hall", "B"}));
    // A hole off to the side: the portal stays hidden.
    Level aside(hall(R"(, "holes": [[[10, 1, 1.5], [10, 1, 2.5], [10, 2, 2.5], [10, 2, 1.5]]])"));
    EXPECT_EQ(aside.zones_seen(eye, target), Names({"hall"}));
}

// Four rooms in a ring, each joined to the next: the walk must end, and sees what the frustum
// reaches.
const char* kRing = R"({
    "zones": [{"name": "A", "boxes": [{"min": [0, 0, 0], "max": [5, 3, 5]}]},
              {"name": "B", "boxes": [{"min": [5, 0, 0], "max": [10, 3, 5]}]},
              {"name": "C", "boxes": [{"min": [0, 0, 5], "max": [5, 3, 10]}]},
              {"name": "D", "boxes": [{"min": [5, 0, 5], "max": [10, 3, 10]}]}],
    "portals": [{"zones": ["A", "B"], "vertices": [[5, 0, 2], [5, 0, 3], [5, 3, 3], [5, 3, 2]]},
                {"zones": ["B", "D"], "vertices": [[7, 0, 5], [8, 0, 5], [8, 3, 5], [7, 3, 5]]},
                {"zones": ["D", "C"], "vertices": [[5, 0, 7], [5, 0, 8], [5, 3, 8], [5, 3, 7]]},
                {"zones": ["C", "A"], "vertices": [[2, 0, 5], [3, 0, 5], [3, 3, 5], [2, 3, 5]]}]})";

TEST(Visibility, ALoopOfRoomsEndsAndShowsWhatIsInSight) {
    Level level(kRing);
    EXPECT_EQ(level.zones_seen(Vec3(1, 1.5f, 2.5f), Vec3(10, 1.5f, 2.5f)), Names({"A", "B"}));
    // Diagonally, with a 90° view: B through its door, C through its door, and D through C's
    // door to D (rays leaving A at x/z slopes of 0.4 to 0.8 reach x = 5 at z = 7.5 to 12.5).
    EXPECT_EQ(
        level.zones_seen(Vec3(1, 1.5f, 2.5f), Vec3(2, 1.5f, 3.5f), CullLevel::kOccluders, 90.0f),
        Names({"A", "B", "C", "D"}));
}

// A long bench through the shut door between A and B: in A and in B, and drawn when either
// side of it is in sight; a crate wholly in A is not drawn for a camera in B.
TEST(Visibility, AnObjectInTwoZonesIsDrawnWhenEitherIsVisible) {
    std::string json = kCorridor;
    json.replace(json.find("[8, 3, 2]]}"), std::string("[8, 3, 2]]}").size(),
                 "[8, 3, 2]], \"open\": false}");
    json.insert(json.size() - 1, R"(, "objects": [
        {"type": "box", "name": "bench", "min": [8.5, 0, 1], "max": [9.5, 0.5, 3]},
        {"type": "box", "name": "crate in A", "min": [8.5, 0, 0.2], "max": [9.5, 0.5, 0.8]}])");
    Level level(json);
    const Vec3 in_b(9, 1.5f, 8), towards_door(9, 0.3f, 2.5f);
    EXPECT_EQ(level.zones_seen(in_b, towards_door), Names({"B"}));
    auto draw = level.drawn(in_b, towards_door);
    EXPECT_EQ(draw[0], 1);
    EXPECT_EQ(draw[1], 0);
    const Vec3 in_a(2, 1.5f, 1), towards_bench(9, 0.3f, 1.5f);
    EXPECT_EQ(level.zones_seen(in_a, towards_bench), Names({"A"}));
    draw = level.drawn(in_a, towards_bench);
    EXPECT_EQ(draw[0], 1);
    EXPECT_EQ(draw[1], 1);
}

// A ball that rolls from C (behind a shut door) into B (in sight), re-assigned to zones every
// frame.
TEST(Visibility, ADynamicObjectIsReassignedAsItMoves) {
    std::string json = kCorridor;
    json.replace(json.find("[8, 3, 12]]}"), std::string("[8, 3, 12]]}").size(),
                 "[8, 3, 12]], \"open\": false}");
    json.insert(json.size() - 1, R"(, "objects": [
        {"type": "sphere", "name": "ball", "center": [9, 0.5, 15], "radius": 0.4, "dynamic": true},
        {"type": "box", "name": "the shut door", "min": [8, 0, 11.95], "max": [10, 3, 12.05]}])");
    Level level(json);
    const Vec3 eye(9, 1.5f, 0.5f), target(9, 1, 10);  // from A, through A's door, up B
    EXPECT_EQ(level.zones_seen(eye, target), Names({"A", "B"}));
    Instance& ball = level.scene.instances[0];
    level.scene.settings.width = level.scene.settings.height = 32;
    level.scene.background = Color(0.5f);  // the unlit ball shows dark against it
    RasterRenderer renderer(level.scene, level.scene.settings.raster());
    const Camera camera = Camera::look_at(eye, target, Vec3(0, 1, 0), 60.0f);
    // Each position: the verdict, and the culled frame equal to the unculled one.
    auto check = [&](uint8_t expected) {
        const std::vector<uint8_t> draw = level.culler->cull(camera, 1.0f, CullLevel::kOccluders);
        EXPECT_EQ(draw[0], expected);
        Image culled = renderer.render(camera, RasterShading::kPhong, &draw);
        Image all = renderer.render(camera, RasterShading::kPhong);
        EXPECT_EQ(0, std::memcmp(culled.pixels.data(), all.pixels.data(),
                                 all.pixels.size() * sizeof(Color)));
        return all;
    };
    Image hidden = check(0);
    ball.world_from_object = Transform::translate(Vec3(0, 0, -8));  // now at z = 7, in B
    Image seen = check(1);
    EXPECT_NE(0, std::memcmp(hidden.pixels.data(), seen.pixels.data(),
                             seen.pixels.size() * sizeof(Color)));  // the ball is in the picture
    ball.world_from_object = Transform::translate(Vec3(0, 0, 0));
    check(0);
}

// The debug views: the portal in front of the camera is tinted green in the frame; on the map the
// zones found visible are green and the others dark.
TEST(Visibility, DebugViewsShowPortalsAndVisibleZones) {
    std::string json = kCorridor;
    json.replace(json.find("[8, 3, 12]]}"), std::string("[8, 3, 12]]}").size(),
                 "[8, 3, 12]], \"open\": false}");
    Level level(json);
    const Vec3 eye(9, 1.5f, 0.5f), target(9, 1.5f, 2);
    Camera camera = Camera::look_at(eye, target, Vec3(0, 1, 0), 60.0f);
    level.culler->cull(camera, 1.0f, CullLevel::kOccluders);
    Image frame(32, 32);
    draw_level_overlay(frame, camera, level.scene.level, *level.culler);
    // The open portal fills the view; the shut one far behind it only its middle.
    Color side = frame.at(4, 16), middle = frame.at(16, 16);
    EXPECT_GT(side.y, 0.2f);
    EXPECT_GT(side.y, 2.0f * side.x);
    EXPECT_GT(middle.x, side.x + 0.2f);
    Image map = level_map(level.scene.level, camera, 1.0f, *level.culler, 200);
    // The map spans x 0..10, z 0..20 (the camera inside): scale (200 − 8) / 20 = 9.6, offset 4.
    auto at = [&](float x, float z) { return map.at(int(4 + x * 9.6f), int(4 + z * 9.6f)); };
    Color a = at(5, 1), c = at(9, 18);  // A is visible; C, behind a shut door, is not
    EXPECT_EQ(level.zones_seen(eye, target), Names({"A", "B"}));
    EXPECT_GT(a.y, 0.3f);
    EXPECT_LT(c.y, 0.1f);
}

}  // namespace
}  // namespace glint
