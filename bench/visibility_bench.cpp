// Visibility culling on generated levels of 10, 100 and 1,000 rooms (glint gen-level), along each
// level's camera path: the culling time per frame, the triangles drawn against the triangles of
// the objects that are exactly visible (those with a pixel in an ID-buffer render without
// culling), and whole frames (culling + rasterizing) with culling all against none. Then, with
// --random N, the same culling from N random cameras of every region of levels of 100, 1,000
// and 10,000 rooms (test::random_level_camera: inside rooms, in and beside doorways, outdoors
// around, behind, above and below the building): median, 95th percentile and maximum, with and
// without the occlusion buffer.
//
//   visibility_bench [--frames F] [--width W] [--height H] [--random N] [--rooms R ...]
//
// Medians over the path's frames; one process, so the ratios are measured side by side.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "io/json_scene_loader.h"
#include "raster/raster_renderer.h"
#include "support/level_cameras.h"
#include "support/visible_triangles.h"
#include "visibility/camera_path.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"

namespace {

using namespace glint;
using namespace glint::test;
using Clock = std::chrono::steady_clock;

}  // namespace

// Culling from random cameras of every region of a level of `rooms` rooms.
void random_cameras(int rooms, int cameras, int width, int height) {
    Scene scene;
    Diagnostics diagnostics;
    load_json_scene_from_string(generate_level(rooms, 1).dump(), "level.json", ".", scene,
                                diagnostics);
    const RasterSettings settings{width, height, true};
    const float aspect = float(width) / float(height);
    const std::vector<uint32_t> triangles = RasterRenderer(scene, settings).triangle_counts();
    VisibilityCuller culler(scene, triangles);
    VisibilityCuller without_buffer(scene, triangles, 4, 0);  // the same, no occlusion buffer
    Scene ids = id_scene(scene);
    RasterRenderer id_renderer(ids, settings);
    Rng rng(uint64_t(rooms), 9);
    std::vector<double> cull_ms, ratio, inside, outside, ratio_without, outside_without;
    for (int c = 0; c < cameras; ++c) {
        const int kind = c % test::kLevelCameraKinds;
        const Camera camera = test::random_level_camera(scene, rng, kind);
        CullStats stats;
        std::vector<double> times;
        for (int repeat = 0; repeat < 3; ++repeat) {
            culler.cull(camera, aspect, CullLevel::kAll, &stats);
            times.push_back(stats.milliseconds);
        }
        cull_ms.push_back(median(times));
        const uint64_t exact = exactly_visible(id_renderer, camera, triangles);
        if (exact == 0) continue;
        const double r = double(stats.triangles_drawn) / double(exact);
        ratio.push_back(r);
        (kind <= 2 ? inside : outside).push_back(r);
        without_buffer.cull(camera, aspect, CullLevel::kAll, &stats);
        ratio_without.push_back(double(stats.triangles_drawn) / double(exact));
        if (kind > 2) outside_without.push_back(ratio_without.back());
    }
    uint64_t all = 0;
    for (uint32_t t : triangles) all += t;
    fmt::print(
        "| {} | {} | {} | {:.3f} / {:.3f} / {:.3f} | {:.2f} / {:.2f} / {:.2f} | {:.2f} | {:.2f} "
        "| {:.2f} / {:.2f} / {:.2f} | {:.2f} |\n",
        rooms, all, cameras, median(cull_ms), percentile(cull_ms, 0.95), largest(cull_ms),
        median(ratio), percentile(ratio, 0.95), largest(ratio), median(inside), median(outside),
        median(ratio_without), percentile(ratio_without, 0.95), largest(ratio_without),
        median(outside_without));
    std::fflush(stdout);
}

int main(int argc, char** argv) {
    int frames = 60, width = 640, height = 360, cameras = 0;
    std::vector<int> random_rooms;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        if (a == "--frames") frames = std::stoi(argv[i + 1]);
        if (a == "--width") width = std::stoi(argv[i + 1]);
        if (a == "--height") height = std::stoi(argv[i + 1]);
        if (a == "--random") cameras = std::stoi(argv[i + 1]);
        if (a == "--rooms") random_rooms.push_back(std::stoi(argv[i + 1]));
    }
    if (cameras > 0) {
        if (random_rooms.empty()) random_rooms = {100, 1000, 10000};
        fmt::print(
            "| rooms | triangles | cameras | culling ms (median / p95 / max) | drawn / exactly "
            "visible (median / p95 / max) | median, inside rooms and doorways | median, "
            "outdoors | without the occlusion buffer: drawn / visible | median outdoors |\n"
            "|---|---|---|---|---|---|---|---|---|\n");
        for (int rooms : random_rooms) random_cameras(rooms, cameras, width, height);
        return 0;
    }
    fmt::print(
        "| rooms | objects | triangles | culling ms/frame (median, max) | drawn / exactly visible "
        "triangles (median) | frame ms, cull all | frame ms, cull none |\n");
    fmt::print("|---|---|---|---|---|---|---|\n");
    for (int rooms : {10, 100, 1000}) {
        Scene scene;
        Diagnostics diagnostics;
        load_json_scene_from_string(generate_level(rooms, 1).dump(), "level.json", ".", scene,
                                    diagnostics);
        const RasterSettings settings{width, height, true};
        const float aspect = float(width) / float(height);
        RasterRenderer renderer(scene, settings);
        const std::vector<uint32_t> triangles = renderer.triangle_counts();
        VisibilityCuller culler(scene, triangles);
        Scene ids = id_scene(scene);
        RasterRenderer id_renderer(ids, settings);
        uint64_t all_triangles = 0;
        for (uint32_t t : triangles) all_triangles += t;

        std::vector<double> cull_ms, ratio, frame_all, frame_none;
        double worst = 0.0;
        for (int f = 0; f < frames; ++f) {
            Camera camera = camera_on_path(scene, frames > 1 ? float(f) / float(frames - 1) : 0.0f);
            CullStats stats;
            for (int repeat = 0; repeat < 5; ++repeat) {  // warm, then the median of the rest
                culler.cull(camera, aspect, CullLevel::kAll, &stats);
                if (repeat > 0) cull_ms.push_back(stats.milliseconds);
                worst = std::max(worst, stats.milliseconds);
            }
            const uint64_t exact = exactly_visible(id_renderer, camera, triangles);
            if (exact > 0) ratio.push_back(double(stats.triangles_drawn) / double(exact));

            auto time_frame = [&](CullLevel level) {
                auto start = Clock::now();
                const auto& draw = culler.cull(camera, aspect, level);
                renderer.render(camera, RasterShading::kPhong, &draw);
                return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            };
            frame_all.push_back(time_frame(CullLevel::kAll));
            frame_none.push_back(time_frame(CullLevel::kNone));
        }
        fmt::print("| {} | {} | {} | {:.4f}, {:.4f} | {:.2f} | {:.1f} | {:.1f} |\n", rooms,
                   scene.instances.size(), all_triangles, median(cull_ms), worst, median(ratio),
                   median(frame_all), median(frame_none));
        std::fflush(stdout);
    }
    return 0;
}
