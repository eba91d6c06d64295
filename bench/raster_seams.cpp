// Where separate meshes meet: the rasterizer's normals view of generated levels of 10, 100 and
// 1,000 rooms (glint gen-level --rooms N --seed S) against ray casting through the same pixel
// centres, from the level's own camera and random cameras of every kind (in rooms, in
// doorways, outdoors, behind the buildings). Prints, per level, the pixels where the two see
// different surfaces, split into edge pixels (an edge runs through the centre; both are right)
// and wrong ones (a crack, a hidden face, a missing surface). See tests/support/
// surface_agreement.h for the rule.
//
//   raster_seams [--cameras N] [--width W] [--height H] [--seed S]
#include <fmt/core.h>

#include <string>

#include "core/diagnostics.h"
#include "core/rng.h"
#include "io/json_scene_loader.h"
#include "render/render_options.h"
#include "support/level_cameras.h"
#include "support/surface_agreement.h"
#include "visibility/level_generator.h"

int main(int argc, char** argv) {
    using namespace glint;
    int cameras = 60, width = 480, height = 270;
    uint64_t seed = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--cameras") cameras = std::stoi(argv[i + 1]);
        if (a == "--width") width = std::stoi(argv[i + 1]);
        if (a == "--height") height = std::stoi(argv[i + 1]);
        if (a == "--seed") seed = std::stoull(argv[i + 1]);
    }
    fmt::print("{:>6} {:>8} {:>10} {:>8} {:>8} {:>8}\n", "rooms", "cameras", "pixels", "differ",
               "edge", "wrong");
    for (int rooms : {10, 100, 1000}) {
        Scene scene;
        Diagnostics diagnostics;
        RenderSection section;
        load_json_scene_from_string(generate_level(rooms, seed).dump(), "level.json", ".", scene,
                                    diagnostics, &section);
        RasterSettings settings;
        settings.width = width;
        settings.height = height;
        RasterRenderer raster(scene, settings);
        const test::RasterSurfaceCheck check(scene);
        test::SurfaceAgreement total = check.compare(raster, scene.camera, width, height);
        Rng rng(seed, 11);
        for (int i = 0; i < cameras; ++i) {
            const Camera camera = test::random_level_camera(scene, rng, i % 5);
            const test::SurfaceAgreement one = check.compare(raster, camera, width, height);
            if (one.wrong > 0)
                fmt::print("  camera {} (kind {}) at {} {} {}:{}\n", i, i % 5, camera.eye().x,
                           camera.eye().y, camera.eye().z, one.first_wrong);
            total += one;
        }
        fmt::print("{:>6} {:>8} {:>10} {:>8} {:>8} {:>8}\n", rooms, cameras + 1, total.pixels,
                   total.differ, total.edge, total.wrong);
    }
}
