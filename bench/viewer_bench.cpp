// The viewer's frame loop without presentation (ViewerSession::advance and the conversion to the
// window's 8-bit texture) along a generated level's camera path, as `glint view` plays it (key
// P) at a fixed step: frame time median and 99th percentile, and where the time goes. Then the
// same frames presented through SDL's software renderer to an offscreen window, for the cost
// presentation adds.
//
//   viewer_bench [--rooms N] [--frames F] [--width W] [--height H]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "film/tone_map.h"
#include "io/json_scene_loader.h"
#include "render/render_options.h"
#include "viewer/viewer_panel.h"
#include "viewer/viewer_session.h"
#include "viewer/viewer_window.h"
#include "visibility/level_generator.h"

namespace {

using namespace glint;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(p * double(v.size())))];
}

struct Timings {
    std::vector<double> frame, cull, draw, convert, present;
};

// Plays the path once in `mode` (a view_modes() key), `frames` frames.
Timings play(const Scene& level, const RenderSettings& settings, const char* mode, int frames,
             ViewerWindow* window) {
    ViewerSession session(level, settings, ViewerStart{});
    session.handle({.type = InputEvent::Type::kKeyDown, .key = mode});
    session.handle({.type = InputEvent::Type::kKeyDown, .key = "h"});  // no panel
    session.advance(0.0);  // builds the rasterizer's triangles and the culler's zones
    session.handle({.type = InputEvent::Type::kKeyDown, .key = "p"});
    const double step = 2.0 * double(level.level.camera_path.size() - 1) / double(frames - 1);
    Timings t;
    LoopTiming loop;
    const DisplayEncoder encoder(0.0f, ToneMap::kClamp);
    std::vector<uint8_t> rgb;
    for (int f = 0; f < frames; ++f) {
        const Clock::time_point begin = Clock::now();
        // The frame and its bytes for the window (raster frames encode them tile by tile).
        const ViewFrame& frame = session.advance(f == 0 ? 0.0 : step);
        t.frame.push_back(ms_since(begin));
        // What encoding the finished frame in a pass of its own costs, for the breakdown.
        const Clock::time_point converted = Clock::now();
        encoder.encode(*frame.image, rgb);
        t.convert.push_back(ms_since(converted));
        t.cull.push_back(frame.cull->milliseconds);
        t.draw.push_back(frame.render_ms - frame.cull->milliseconds);
        if (window) {
            const Clock::time_point shown = Clock::now();
            window->draw(*frame.display, frame.image->width, frame.image->height, {}, 0,
                         [&] { draw_panel(session, loop); });
            window->present();
            t.present.push_back(ms_since(shown));
        }
    }
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    int rooms = 1000, frames = 200, width = 1280, height = 720;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--rooms") rooms = std::stoi(argv[i + 1]);
        if (a == "--frames") frames = std::max(2, std::stoi(argv[i + 1]));
        if (a == "--width") width = std::stoi(argv[i + 1]);
        if (a == "--height") height = std::stoi(argv[i + 1]);
    }
    Scene level;
    Diagnostics diagnostics;
    RenderSection section;
    load_json_scene_from_string(generate_level(rooms, 1).dump(), "level.json", ".", level,
                                diagnostics, &section);
    RenderSettings settings = read_render_settings(section);
    settings.width = width;
    settings.height = height;

    const Timings phong = play(level, settings, "1", frames, nullptr);
    const Timings unlit = play(level, settings, "3", frames, nullptr);
    ViewerWindow window("viewer_bench", width, height, true);
    const Timings shown = play(level, settings, "1", frames, &window);

    const auto fps = [](double ms) { return 1000.0 / ms; };
    const double median = percentile(phong.frame, 0.5), p99 = percentile(phong.frame, 0.99);
    fmt::print("{} rooms, {}x{}, raster phong, fog, culling all, {} frames along the path\n", rooms,
               width, height, frames);
    fmt::print("| frame loop without presentation | median | 99th percentile |\n|---|---|---|\n");
    fmt::print("| frame ms | {:.2f} | {:.2f} |\n", median, p99);
    fmt::print("| fps | {:.1f} | {:.1f} |\n\n", fps(median), fps(p99));
    fmt::print("| stage (medians, ms) | |\n|---|---|\n");
    fmt::print("| culling | {:.3f} |\n", percentile(phong.cull, 0.5));
    fmt::print("| raster (the unlit shader's draw) | {:.2f} |\n", percentile(unlit.draw, 0.5));
    fmt::print("| shading (phong's draw − unlit's) | {:.2f} |\n",
               percentile(phong.draw, 0.5) - percentile(unlit.draw, 0.5));
    fmt::print(
        "| to 8-bit sRGB for the window, as a pass of its own (the frame does it tile by "
        "tile) | {:.2f} |\n",
        percentile(phong.convert, 0.5));
    fmt::print("| present (SDL software renderer, offscreen, panel off) | {:.2f} |\n",
               percentile(shown.present, 0.5));
    fmt::print("| whole frame with presentation | {:.2f} ({:.1f} fps) |\n",
               percentile(shown.frame, 0.5) + percentile(shown.present, 0.5),
               fps(percentile(shown.frame, 0.5) + percentile(shown.present, 0.5)));
}
