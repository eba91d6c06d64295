#include "visibility/zone_finder.h"

#include <gtest/gtest.h>

#include <string>

#include "core/rng.h"
#include "raster/raster_renderer.h"
#include "support/level_cameras.h"
#include "support/test_support.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"
#include "visibility/zone_grid.h"

namespace glint {
namespace {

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

// The zones found for a generated level exported as plain geometry cull nothing that shows:
// from random cameras of every region, the culled image equals the unculled one; and they do
// cull.
TEST(ZoneFinder, FoundZonesNeverHideAVisiblePixel) {
    const nlohmann::ordered_json json = generate_level(8, 3);
    const test::SceneJob full = test::scene_from_json(json.dump());
    test::SceneJob mesh = test::scene_from_json(geometry_only(json).dump());
    Diagnostics diagnostics;
    mesh.level = find_zones(mesh, ZoneFinderSettings{}, diagnostics).level;
    EXPECT_GE(mesh.level.zones.size(), 4u);
    EXPECT_GE(mesh.level.portals.size(), 3u);
    RasterRenderer renderer(mesh, RasterSettings{96, 54, true});
    VisibilityCuller culler(mesh, renderer.triangle_counts());
    const std::vector<uint8_t> all(mesh.instances.size(), 1);
    Rng rng(24, 12);
    uint64_t culled = 0;
    for (int c = 0; c < 160; ++c) {
        const Camera camera = test::random_level_camera(full, rng, c % test::kLevelCameraKinds);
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

}  // namespace
}  // namespace glint
