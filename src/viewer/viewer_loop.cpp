#include "viewer/viewer_loop.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "core/file_writer.h"
#include "film/tone_map.h"
#include "io/image_io.h"
#include "viewer/viewer_panel.h"
#include "viewer/viewer_window.h"
#include "visibility/cull_report.h"

namespace glint {

namespace {

constexpr int kInsetSize = 256;

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

int last_frame_of(const ViewerRun& run) {
    if (run.replay) return run.replay->frames;
    int last = 0;
    for (const auto& shots : {run.screenshots, run.captures})
        for (const auto& [frame, path] : shots) last = std::max(last, frame + 1);
    return last;
}

void write_shots(const std::vector<std::pair<int, std::string>>& shots, int frame,
                 const std::function<void(const std::string&)>& write) {
    for (const auto& [at, path] : shots)
        if (at == frame) write(path);
}

}  // namespace

int run_viewer(ViewerSession& session, const ViewerRun& run) {
    for (const auto& shots : {run.screenshots, run.captures})
        for (const auto& [frame, path] : shots) check_image_output(path);
    if (run.record) prepare_output(*run.record);
    if (run.stats_json) prepare_output(*run.stats_json);

    const bool headless = run.headless();
    const int width = run.replay ? run.replay->width : run.width;
    const int height = run.replay ? run.replay->height : run.height;
    ViewerWindow window("glint view", width, height, headless);
    int drawable_w = 0, drawable_h = 0;
    window.size(drawable_w, drawable_h);
    session.set_viewport(drawable_w, drawable_h);

    // A recorded session replays at the same fixed step it was recorded with.
    const double time_step = run.replay ? run.replay->time_step : 1.0 / 60.0;
    const bool fixed_step = headless || run.record;
    InputLog recorded{time_step, drawable_w, drawable_h, 0, {}};
    const int frames = last_frame_of(run);
    size_t next_event = 0;
    bool minimized = false;
    int shots_taken = 0;
    std::vector<CullStats> stats;  // of the raster frames
    std::vector<int> stats_frames;
    LoopTiming timing;
    Clock::time_point last = Clock::now(), second = last;
    int frames_this_second = 0;

    int frame = 0;
    for (; !headless || frame < frames; ++frame) {
        const Clock::time_point begin = Clock::now();
        std::vector<InputEvent> events = window.poll();
        if (headless) {
            // Only the replay moves a headless run; closing its window still ends it.
            std::erase_if(events,
                          [](const InputEvent& e) { return e.type != InputEvent::Type::kQuit; });
            const auto& log = run.replay ? run.replay->events : std::vector<InputLog::Entry>{};
            for (; next_event < log.size() && log[next_event].frame == frame; ++next_event)
                events.push_back(log[next_event].event);
        }
        for (const InputEvent& e : events) {
            if (e.type == InputEvent::Type::kMinimize) minimized = true;
            if (e.type == InputEvent::Type::kRestore) minimized = false;
            session.handle(e);
            if (run.record) recorded.events.push_back({frame, e});
        }
        if (session.quit_requested()) {
            ++frame;  // the quit is this frame's event: the log holds it
            break;
        }
        const double elapsed = std::min(milliseconds_since(last) / 1000.0, 0.1);
        last = Clock::now();
        if (minimized) {  // nothing to draw: wait for the window to come back
            if (!headless) window.wait(100);
            continue;
        }
        const ViewFrame& shown = session.advance(fixed_step ? time_step : elapsed);
        if (shown.cull) {
            stats.push_back(*shown.cull);
            stats_frames.push_back(frame);
        }
        const Image& image = *shown.image;
        std::vector<uint8_t> inset;
        if (session.state().map)
            if (Image map = session.map(kInsetSize); map.width > 0)
                inset = to_display_rgb8(map, 0.0f, ToneMap::kClamp);
        const Clock::time_point present_begin = Clock::now();
        window.draw(*shown.display, image.width, image.height, inset, kInsetSize,
                    [&] { draw_panel(session, timing); });

        write_shots(run.screenshots, frame,
                    [&](const std::string& path) { fmt::print("{}\n", session.screenshot(path)); });
        if (session.screenshot_requested()) {
            const std::string path = fmt::format("glint-view-{}.png", shots_taken++);
            fmt::print("{}\n", session.screenshot(path));
            std::fflush(stdout);
        }
        write_shots(run.captures, frame, [&](const std::string& path) {
            write_image(path, window.capture(), ImageWriteOptions{.png_linear = true});
        });
        window.present();
        timing.present_ms = milliseconds_since(present_begin);
        timing.frame_ms = milliseconds_since(begin);
        ++frames_this_second;
        if (const double ms = milliseconds_since(second); ms >= 1000.0) {
            timing.fps = 1000.0 * frames_this_second / ms;
            frames_this_second = 0;
            second = Clock::now();
        }
    }
    if (run.record) {
        recorded.frames = std::max(frame, 1);
        write_input_log(*run.record, recorded);
    }
    if (run.stats_json) write_cull_stats_json(*run.stats_json, stats, stats_frames);
    return 0;
}

}  // namespace glint
