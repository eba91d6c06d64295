#include <gtest/gtest.h>

#include "core/rng.h"
#include "io/json_scene_loader.h"
#include "support/level_cameras.h"
#include "support/visible_triangles.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"

// Culling is tight from cameras the project did not choose (issue 16, item 2): over random
// cameras of every region in and around a generated level of 100 rooms, the median of the
// triangles drawn over those of the objects with a pixel in an unculled ID render is at most
// 1.5. It was 2.5 while the outdoor zone reached the outer walls' mid-planes (so every inner
// wall and floor meeting them was drawn from outdoors) and the facades had no anti-portals.

namespace glint {
namespace {

TEST(Tightness, DrawsLittleMoreThanIsSeenFromRandomCameras) {
    Scene scene;
    Diagnostics diagnostics;
    load_json_scene_from_string(generate_level(100, 1).dump(), "level.json", ".", scene,
                                diagnostics);
    const RasterSettings settings{320, 180, true};
    const std::vector<uint32_t> triangles = RasterRenderer(scene, settings).triangle_counts();
    VisibilityCuller culler(scene, triangles);
    Scene ids = test::id_scene(scene);
    RasterRenderer id_renderer(ids, settings);
    Rng rng(100, 9);
    std::vector<double> ratio, outdoors;
    for (int c = 0; c < 96; ++c) {
        const int kind = c % test::kLevelCameraKinds;
        const Camera camera = test::random_level_camera(scene, rng, kind);
        CullStats stats;
        culler.cull(camera, 320.0f / 180.0f, CullLevel::kAll, &stats);
        const uint64_t exact = test::exactly_visible(id_renderer, camera, triangles);
        if (exact == 0) continue;
        ratio.push_back(double(stats.triangles_drawn) / double(exact));
        if (kind > 2) outdoors.push_back(ratio.back());
    }
    ASSERT_GT(ratio.size(), 80u);
    EXPECT_LE(test::median(ratio), 1.5);
    EXPECT_LE(test::median(outdoors), 2.5);
}

}  // namespace
}  // namespace glint
