// Visibility culling on generated levels of 10, 100 and 1,000 rooms (glint gen-level), along each
// level's camera path: the culling time per frame, the triangles drawn against the triangles of
// the objects that are exactly visible (those with a pixel in an ID-buffer render without
// culling), and whole frames (culling + rasterizing) with culling all against none.
//
//   visibility_bench [--frames F] [--width W] [--height H]
//
// Medians over the path's frames; one process, so the ratios are measured side by side.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "io/json_scene_loader.h"
#include "raster/raster_renderer.h"
#include "visibility/camera_path.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"

namespace {

using namespace glint;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// The same scene with every instance unlit in a colour of its own: instance i is red = i + 1.
Scene id_scene(const Scene& scene) {
    Scene ids = scene;
    ids.fog = FogSettings{};
    ids.materials.resize(1);
    for (size_t i = 0; i < ids.instances.size(); ++i) {
        Material m;
        m.unlit = true;
        m.base_color = Color(float(i + 1), 0.0f, 0.0f);
        ids.instances[i].material = ids.add_material(m);
        ids.instances[i].override_face_materials = true;
    }
    ids.background = Color(0.0f);
    return ids;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 60, width = 640, height = 360;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        if (a == "--frames") frames = std::stoi(argv[i + 1]);
        if (a == "--width") width = std::stoi(argv[i + 1]);
        if (a == "--height") height = std::stoi(argv[i + 1]);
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
            const Image& id = id_renderer.render(camera, RasterShading::kUnlit);
            std::set<uint32_t> visible;
            for (const Color& c : id.pixels)
                if (c.x > 0.5f) visible.insert(uint32_t(c.x + 0.5f) - 1);
            uint64_t exact = 0;
            for (uint32_t i : visible) exact += triangles[i];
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
