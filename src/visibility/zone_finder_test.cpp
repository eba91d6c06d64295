#include "visibility/zone_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rng.h"
#include "io/scene_loader.h"
#include "raster/raster_renderer.h"
#include "support/level_cameras.h"
#include "support/test_support.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"
#include "visibility/zone_grid.h"

namespace glint {
namespace {

int32_t zone_at(const VisibilityLevel& level, Vec3 p) {
    for (size_t z = 0; z < level.zones.size(); ++z)
        for (const Bounds3& box : level.zones[z].boxes)
            if (glm::all(glm::lessThanEqual(box.min, p)) &&
                glm::all(glm::lessThanEqual(p, box.max)))
                return int32_t(z);
    return -1;
}

bool portal_between(const VisibilityLevel& level, int32_t a, int32_t b, Vec3 p) {
    for (const Portal& portal : level.portals) {
        const Bounds3 box = polygon_bounds(portal.vertices);
        if (((portal.zones[0] == a && portal.zones[1] == b) ||
             (portal.zones[0] == b && portal.zones[1] == a)) &&
            glm::all(glm::lessThanEqual(box.min - 1e-4f, p)) &&
            glm::all(glm::lessThanEqual(p, box.max + 1e-4f)))
            return true;
    }
    return false;
}

// Whether the segment from p to q, between two zones, crosses a portal between them (the found
// portals are rectangles in grid planes).
bool crosses_portal(const VisibilityLevel& level, Vec3 p, Vec3 q) {
    const int32_t a = zone_at(level, p), b = zone_at(level, q);
    if (a == b) return true;
    for (const Portal& portal : level.portals) {
        if (!((portal.zones[0] == a && portal.zones[1] == b) ||
              (portal.zones[0] == b && portal.zones[1] == a)))
            continue;
        const Vec3 n = polygon_normal(portal.vertices);
        const float dp = glm::dot(p - portal.vertices[0], n),
                    dq = glm::dot(q - portal.vertices[0], n);
        if ((dp > 0.0f) == (dq > 0.0f)) continue;
        const Vec3 hit = p + (q - p) * (dp / (dp - dq));
        const Bounds3 box = polygon_bounds(portal.vertices);
        if (glm::all(glm::lessThanEqual(box.min - 1e-4f, hit)) &&
            glm::all(glm::lessThanEqual(hit, box.max + 1e-4f)))
            return true;
    }
    return false;
}

// Two 4 × 3 × 4 m rooms side by side under one roof, joined by a 1.2 m doorway in the wall
// between them, the first with a doorway to the outside; walls and floors 0.2 m thick, ending
// at coordinates that floats do not hold exactly (1.4, 2.6).
constexpr const char* kTwoRooms = R"({
  "materials": {"wall": {"base_color": [0.8, 0.8, 0.8]}},
  "objects": [
    {"type": "box", "material": "wall", "min": [-0.1, -0.1, -0.1], "max": [8.1, 0.1, 4.1]},
    {"type": "box", "material": "wall", "min": [-0.1, 2.9, -0.1], "max": [8.1, 3.1, 4.1]},
    {"type": "box", "material": "wall", "min": [-0.1, 0, -0.1], "max": [0.1, 3, 4.1]},
    {"type": "box", "material": "wall", "min": [7.9, 0, -0.1], "max": [8.1, 3, 4.1]},
    {"type": "box", "material": "wall", "min": [-0.1, 0, 3.9], "max": [8.1, 3, 4.1]},
    {"type": "box", "material": "wall", "min": [-0.1, 0, -0.1], "max": [1.4, 3, 0.1]},
    {"type": "box", "material": "wall", "min": [2.6, 0, -0.1], "max": [8.1, 3, 0.1]},
    {"type": "box", "material": "wall", "min": [1.4, 2.2, -0.1], "max": [2.6, 3, 0.1]},
    {"type": "box", "material": "wall", "min": [3.9, 0, -0.1], "max": [4.1, 3, 1.4]},
    {"type": "box", "material": "wall", "min": [3.9, 0, 2.6], "max": [4.1, 3, 4.1]},
    {"type": "box", "material": "wall", "min": [3.9, 2.2, 1.4], "max": [4.1, 3, 2.6]},
    {"type": "box", "material": "wall", "min": [-20, -1, -20], "max": [30, -0.1, 30]}
  ]
})";

// The same near the origin and 1e3 and 1e5 m from it (where floats are 0.008 m apart).
class TwoRooms : public ::testing::TestWithParam<float> {};

TEST_P(TwoRooms, JoinedByAPortalOverTheirDoorway) {
    const Vec3 offset(GetParam(), 0.0f, GetParam());
    test::SceneJob job = test::scene_from_json(kTwoRooms);
    for (Box& box : job.boxes) box.min += offset, box.max += offset;
    Diagnostics diagnostics;
    const VisibilityLevel level = find_zones(job, ZoneFinderSettings{}, diagnostics).level;
    ASSERT_EQ(level.zones.size(), 3u) << "offset " << GetParam();
    auto zone_of = [&](Vec3 p) { return zone_at(level, p + offset); };
    auto between = [&](int32_t a, int32_t b, Vec3 p) {
        return portal_between(level, a, b, p + offset);
    };
    const int32_t west = zone_of(Vec3(2, 1.5f, 2)), east = zone_of(Vec3(6, 1.5f, 2)),
                  outside = zone_of(Vec3(2, 1.5f, -5));
    ASSERT_GE(west, 0);
    ASSERT_GE(east, 0);
    ASSERT_GE(outside, 0);
    EXPECT_NE(west, east);
    EXPECT_NE(west, outside);
    EXPECT_NE(east, outside);
    // The doorways' openings lie in portals between the zones on either side of them.
    for (float y : {0.1f, 1.1f, 2.1f})
        for (float z : {1.45f, 2.0f, 2.55f}) EXPECT_TRUE(between(west, east, Vec3(4, y, z)));
    EXPECT_TRUE(between(west, outside, Vec3(2, 1.1f, 0)));
    // None between the east room and the outside: a wall and the floor are in between.
    for (const Portal& portal : level.portals)
        EXPECT_FALSE((portal.zones[0] == east && portal.zones[1] == outside) ||
                     (portal.zones[0] == outside && portal.zones[1] == east));
    // Anti-portals lie in the walls: the long north wall's mid-plane holds one.
    bool north = false;
    for (const AntiPortal& a : level.anti_portals) {
        const Bounds3 b = polygon_bounds(a.vertices);
        north = north || (b.min.z == b.max.z && b.min.z > offset.z + 3.9f &&
                          b.max.z < offset.z + 4.1f && b.extent().x > 6.0f);
    }
    EXPECT_TRUE(north);
}

INSTANTIATE_TEST_SUITE_P(ZoneFinder, TwoRooms, ::testing::Values(0.0f, 1e3f, 1e5f));

// A mesh counts as a solid only when it is closed: a cube of 12 triangles fills the faces inside
// it; with one triangle gone it fills none and is warned about.
TEST(ZoneFinder, ClosedMeshesAreSolidsOpenOnesAreNot) {
    auto cube = [](bool closed) {
        Scene scene;
        TriangleMesh mesh;
        mesh.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0},
                          {0, 0, 2}, {2, 0, 2}, {2, 2, 2}, {0, 2, 2}};
        mesh.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                        3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
        if (!closed) mesh.indices.resize(mesh.indices.size() - 3);
        scene.meshes.push_back(mesh);
        Instance inst;
        inst.name = "cube";
        scene.instances.push_back(inst);
        return scene;
    };
    for (bool closed : {true, false}) {
        const Scene scene = cube(closed);
        ZoneGrid grid(scene.finite_bounds(), 0.25);
        Diagnostics diagnostics;
        EXPECT_EQ(mark_solid_faces(scene, grid, diagnostics), closed ? 1u : 0u);
        // Inside the 2 m cube: 7 planes of 8 × 8 faces per axis, minus those whose inset square
        // a triangle's bounds touch (the planes at the cube's sides are its faces).
        EXPECT_EQ(grid.solid_faces(), closed ? 3u * 7 * 8 * 8 : 0u);
        EXPECT_EQ(diagnostics.warnings.size(), closed ? 0u : 1u);
    }
}

// On files glint did not make: Khronos' Box (a cube of 24 corners, split per face, under a
// node's rotation) is one closed solid; McGuire's Cornell box is made of open quads and has none.
TEST(ZoneFinder, ThirdPartyMeshesAreSolidWhenClosed) {
    GLINT_REQUIRE_SHARED();
    struct Case {
        const char* file;
        size_t solids;
    };
    for (const Case& c : {Case{"gltf/khronos-sample-models/Box/glTF/Box.gltf", 1},
                          Case{"obj/mcguire-cornell-box/CornellBox-Original.obj", 0}}) {
        Diagnostics diagnostics;
        const Scene scene = load_scene((test::assets_dir() / c.file).string(), diagnostics);
        ZoneGrid grid(scene.finite_bounds(), 0.1);
        Diagnostics found;
        EXPECT_EQ(mark_solid_faces(scene, grid, found), c.solids) << c.file;
        // The unit cube: 9 inner planes of 10 × 10 faces per axis.
        EXPECT_EQ(grid.solid_faces(), c.solids ? 3u * 9 * 10 * 10 : 0u) << c.file;
        EXPECT_EQ(found.warnings.size(), c.solids ? 0u : 1u) << c.file;
    }
}

// A face is solid only where matter reaches past it on both sides (kFaceDepth of a cell): a slab
// whose top lies 0.3 mm above a grid plane leaves that plane's faces open, so a zone's box that
// ends short of solid faces still holds the slab's top.
TEST(ZoneFinder, AFaceIsSolidOnlyWhereMatterReachesPastIt) {
    const test::SceneJob scene = test::scene_from_json(R"({"objects": [
        {"type": "box", "min": [-1, -1, -1], "max": [1, 0.0003, 1]}]})");
    ZoneGrid grid(scene.finite_bounds(), 0.25);
    Diagnostics diagnostics;
    ASSERT_EQ(mark_solid_faces(scene, grid, diagnostics), 1u);
    auto solid_on_plane = [&](double y) {
        int64_t i = 0;
        while (grid.plane(1, i) < y - 1e-9) ++i;
        size_t count = 0;
        for (int32_t z = 0; z < grid.size()[2]; ++z)
            for (int32_t x = 0; x < grid.size()[0]; ++x)
                count += grid.solid(1, grid.index(x, int32_t(i), z));
        return count;
    };
    EXPECT_EQ(solid_on_plane(0.0), 0u);
    EXPECT_EQ(solid_on_plane(-0.25), 8u * 8u);
}

// A generated level of two floors (doorways, shut doors, a stairwell) and the same level
// exported as plain geometry with the zones found for it; found once for the tests below.
struct FoundLevel {
    test::SceneJob full, mesh;
};

const FoundLevel& found_level() {
    static const FoundLevel level = [] {
        const nlohmann::ordered_json json = generate_level(24, 3);
        FoundLevel l{test::scene_from_json(json.dump()),
                     test::scene_from_json(geometry_only(json).dump())};
        Diagnostics diagnostics;
        l.mesh.level = find_zones(l.mesh, ZoneFinderSettings{}, diagnostics).level;
        return l;
    }();
    return level;
}

// Against the generator's own zones: every open doorway and stairwell it made is found, as a
// portal between the zones on either side or inside one zone (a stairwell joins the rooms it
// climbs between, deeper than an opening); a shut door is a wall; and there are as many zones
// as rooms and outdoors, less the stairwells' joins.
TEST(ZoneFinder, FindsTheGeneratorsOpeningsAndRooms) {
    const FoundLevel& l = found_level();
    const VisibilityLevel& mine = l.full.level;
    const VisibilityLevel& found = l.mesh.level;
    size_t open = 0, joined = 0, stairwells = 0;
    for (const Portal& portal : mine.portals) {
        const Vec3 normal = polygon_normal(portal.vertices);
        Vec3 centre(0.0f);
        for (Vec3 v : portal.vertices) centre += v / float(portal.vertices.size());
        const int32_t a = zone_at(found, centre + 0.4f * normal),
                      b = zone_at(found, centre - 0.4f * normal);
        ASSERT_GE(a, 0) << portal.name;
        ASSERT_GE(b, 0) << portal.name;
        const bool stairwell = std::fabs(normal.y) > 0.5f;
        stairwells += stairwell;
        if (!portal.open) {
            EXPECT_NE(a, b) << portal.name << ": a shut door is a wall";
            EXPECT_FALSE(portal_between(found, a, b, centre)) << portal.name;
            continue;
        }
        ++open;
        if (a == b) {
            ++joined;
            EXPECT_TRUE(stairwell) << portal.name << ": a doorway inside one found zone";
            continue;
        }
        // Sight lines straight through the opening, at its centre and a few centimetres in from
        // its corners, cross a portal between the zones at their ends.
        std::vector<Vec3> through{centre};
        for (Vec3 v : portal.vertices) through.push_back(v + 0.05f * glm::normalize(centre - v));
        for (Vec3 p : through)
            EXPECT_TRUE(crosses_portal(found, p + 0.4f * normal, p - 0.4f * normal)) << portal.name;
    }
    EXPECT_GT(open, 20u);
    EXPECT_GE(stairwells, 1u);
    EXPECT_EQ(found.zones.size(), mine.zones.size() - joined);
}

// The zones found for a generated level exported as plain geometry cull nothing that shows:
// from random cameras of every region, the culled image equals the unculled one; and they do
// cull.
TEST(ZoneFinder, FoundZonesNeverHideAVisiblePixel) {
    const FoundLevel& l = found_level();
    RasterRenderer renderer(l.mesh, RasterSettings{96, 54, true});
    VisibilityCuller culler(l.mesh, renderer.triangle_counts());
    const std::vector<uint8_t> all(l.mesh.instances.size(), 1);
    Rng rng(24, 12);
    uint64_t culled = 0;
    for (int c = 0; c < 160; ++c) {
        const Camera camera = test::random_level_camera(l.full, rng, c % test::kLevelCameraKinds);
        CullStats stats;
        const std::vector<uint8_t>& draw =
            culler.cull(camera, 96.0f / 54.0f, CullLevel::kAll, &stats);
        culled += stats.portals.objects_culled;
        const Image shown = renderer.render(camera, RasterShading::kPhong, &draw);
        const Image everything = renderer.render(camera, RasterShading::kPhong, &all);
        ASSERT_EQ(shown.pixels, everything.pixels) << "camera " << c;
    }
    EXPECT_GT(culled, 500u);
}

// Zones hold what can be seen from them, not what touches them from inside solids: the
// outdoors holds the facades and the roofs, and none of the upper floors' slabs, whose ends lie
// inside the outer walls (drawn from anywhere outdoors while the outdoor zone reached the
// walls' mid-planes) — with the generator's zones none, with the found ones at most the four
// corner rooms' (a box around a corner meets the slab along the corner's edge, off the walls).
TEST(ZoneFinder, TheOutdoorsHoldsTheShellNotWhatMeetsItFromInside) {
    const FoundLevel& l = found_level();
    for (const test::SceneJob* scene : {&l.full, &l.mesh}) {
        const VisibilityLevel& level = scene->level;
        const int32_t outdoors = zone_at(level, Vec3(-30.0f, 5.0f, -30.0f));
        ASSERT_GE(outdoors, 0);
        auto in_outdoors = [&](const Instance& inst) {
            const Bounds3 local = scene->object_bounds(inst);
            Bounds3 world;
            for (int k = 0; k < 8; ++k) world.grow(inst.world_from_object.point(local.corner(k)));
            for (const Bounds3& box : level.zones[size_t(outdoors)].boxes)
                if (glm::all(glm::lessThanEqual(world.min, box.max)) &&
                    glm::all(glm::lessThanEqual(box.min, world.max)))
                    return true;
            return false;
        };
        size_t slabs = 0, slabs_outdoors = 0, roofs = 0, facades = 0;
        for (const Instance& inst : scene->instances) {
            const std::string& name = inst.name;
            if (name.rfind("room 1.", 0) == 0 && name.find("floor") != std::string::npos) {
                ++slabs;
                slabs_outdoors += in_outdoors(inst);
            }
            if (name.find(" roof") != std::string::npos) {
                ++roofs;
                EXPECT_TRUE(in_outdoors(inst)) << name;
            }
            if (name == "room 0.0 south wall (2)" || name == "room 0.0 west wall") {
                ++facades;
                EXPECT_TRUE(in_outdoors(inst)) << name;
            }
        }
        EXPECT_GT(slabs, 8u);
        EXPECT_LE(slabs_outdoors, scene == &l.full ? 0u : 4u);
        EXPECT_GT(roofs, 8u);
        EXPECT_EQ(facades, 2u);
    }
}

// The found anti-portals include the roof and the ground floor's slab, storeys apart and each
// of the whole building (24 × 18 m): a roof hides the rooms from above, the slab from below.
// (While a rectangle within half its shorter side of a larger one holding it was dropped, the
// roof went.)
TEST(ZoneFinder, FindsTheRoofAndTheSlabUnderTheBuilding) {
    const FoundLevel& l = found_level();
    size_t roof = 0, slab = 0;
    for (const AntiPortal& a : l.mesh.level.anti_portals) {
        const Bounds3 b = polygon_bounds(a.vertices);
        const Vec3 e = b.extent();
        if (e.y > 1e-3f || e.x * e.z < 0.9f * 24.0f * 18.0f) continue;
        roof += std::fabs(b.min.y - 6.0f) < 1e-3f;
        slab += std::fabs(b.min.y) < 1e-3f;
    }
    EXPECT_EQ(roof, 1u);
    EXPECT_EQ(slab, 1u);
}

}  // namespace
}  // namespace glint
