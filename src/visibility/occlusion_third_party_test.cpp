#include <gtest/gtest.h>

#include <string>

#include "core/rng.h"
#include "io/scene_loader.h"
#include "raster/raster_renderer.h"
#include "support/test_support.h"
#include "visibility/culler.h"

// The occlusion buffer on scenes that glint did not make: the Cornell boxes of McGuire's archive
// and of Bitterli's pbrt-v4 scenes, and Veach's bidirectional test room. From random cameras
// around and inside each, the image with the buffer's culling equals the image without, pixel
// for pixel, and the buffer culls something over the cameras.

namespace glint {
namespace {

TEST(OcclusionThirdParty, CullsNothingThatShowsInScenesFromOutside) {
    GLINT_REQUIRE_SHARED();
    const char* files[] = {"obj/mcguire-cornell-box/CornellBox-Original.obj",
                           "obj/mcguire-cornell-box/CornellBox-Sphere.obj",
                           "scenes-pbrt-mitsuba/bitterli-pbrt-v4/cornell-box/scene-v4.pbrt",
                           "scenes-pbrt-mitsuba/bitterli-pbrt-v4/veach-bidir/pbrt/scene-v4.pbrt"};
    Rng rng(16, 2);
    uint64_t culled = 0;
    for (const char* file : files) {
        Diagnostics diagnostics;
        const Scene scene = load_scene((test::assets_dir() / file).string(), diagnostics);
        RasterRenderer renderer(scene, RasterSettings{96, 64, true});
        // Counted as many triangles each, so that the stage always pays and runs.
        VisibilityCuller culler(scene, std::vector<uint32_t>(scene.instances.size(), 100000));
        const std::vector<uint8_t> all(scene.instances.size(), 1);
        Bounds3 bounds;
        for (const Instance& inst : scene.instances) {
            const Bounds3 local = scene.object_bounds(inst);
            for (int c = 0; c < 8; ++c) bounds.grow(inst.world_from_object.point(local.corner(c)));
        }
        const Vec3 centre = bounds.center(), extent = bounds.extent();
        for (int c = 0; c < 100; ++c) {
            // Inside the scene's bounds or up to its size outside them, looking at a point in it.
            const float reach = c % 2 ? 0.5f : 1.5f;
            const Vec3 eye =
                centre +
                extent * reach *
                    (Vec3(rng.next_float(), rng.next_float(), rng.next_float()) * 2.0f - 1.0f);
            const Vec3 target =
                bounds.min + extent * Vec3(rng.next_float(), rng.next_float(), rng.next_float());
            Camera camera = Camera::look_at(eye, target, Vec3(0.0f, 1.0f, 0.0f), 50.0f);
            camera.near_clip = 1e-3f * glm::length(extent);
            CullStats stats;
            const std::vector<uint8_t>& draw =
                culler.cull(camera, 1.5f, CullLevel::kOccluders, &stats);
            culled += stats.depth.objects_culled;
            const Image shown = renderer.render(camera, RasterShading::kPhong, &draw);
            const Image everything = renderer.render(camera, RasterShading::kPhong, &all);
            ASSERT_EQ(shown.pixels, everything.pixels) << file << ", camera " << c;
        }
    }
    EXPECT_GT(culled, 0u);
}

}  // namespace
}  // namespace glint
