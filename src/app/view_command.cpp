#include <fmt/core.h>

#include <charconv>

#include "app/commands.h"
#include "app/farm_commands.h"
#include "core/error.h"
#include "core/thread_limit.h"
#include "render/render_options.h"
#include "viewer/viewer_loop.h"
#include "viewer/viewer_session.h"

namespace glint {

namespace {

// The settings the viewer's keys switch: the command line only gives their start.
bool keys_set(const RenderOption& option) {
    for (const char* key : {"integrator", "shading", "cull", "spp", "width", "height"})
        if (std::string_view(option.key ? option.key : "") == key) return true;
    return false;
}

std::vector<std::pair<int, std::string>> frame_files(const std::vector<std::string>& words,
                                                     const char* flag) {
    std::vector<std::pair<int, std::string>> out;
    for (const std::string& word : words) {
        const size_t colon = word.find(':');
        int frame = -1;
        const char* end = word.data() + (colon == std::string::npos ? 0 : colon);
        const auto [stop, error] = std::from_chars(word.data(), end, frame);
        if (colon == std::string::npos || error != std::errc() || stop != end || frame < 0 ||
            colon + 1 == word.size())
            throw InputError("", flag,
                             "expected FRAME:FILE (frames count from 0), got '" + word + "'");
        out.emplace_back(frame, word.substr(colon + 1));
    }
    return out;
}

}  // namespace

void add_view_options(CLI::App& cmd, ViewArgs& a) {
    RenderArgs& r = a.render;
    cmd.add_option("scene", r.scene, "Scene file; default: the built-in scene");
    add_table_flags(cmd, r, {"--aov", "--crop"});  // a view has neither
    cmd.add_option("--fog-eval", r.fog_evaluation,
                   "Where the rasterizer evaluates fog at the start");
    cmd.add_option("--eye", r.eye, "Start camera position x,y,z");
    cmd.add_option("--look-at", r.look_at, "Start camera target x,y,z");
    cmd.add_option("--fov", r.fov, "Vertical field of view in degrees");
    cmd.add_option("--threads", r.threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd.add_option("--replay", a.replay, "Replay recorded input (--record) headless, fixed step");
    cmd.add_option("--record", a.record,
                   "Write the session's input to FILE when it ends (with --replay: what it "
                   "replayed)");
    cmd.add_option("--screenshot-at", a.screenshots,
                   "FRAME:FILE: write frame FRAME as rendered (.png, .exr, .pfm); headless");
    cmd.add_option("--capture-at", a.captures,
                   "FRAME:FILE.png: write the window at frame FRAME, panel included; headless");
    cmd.add_option("--stats-json", a.stats_json,
                   "Write the culling statistics of every raster frame to FILE");
}

int run_view(const ViewArgs& args) {
    ViewerRun run;
    if (args.replay) run.replay = read_input_log(*args.replay);
    run.record = args.record;
    run.stats_json = args.stats_json;
    run.screenshots = frame_files(args.screenshots, "--screenshot-at");
    run.captures = frame_files(args.captures, "--capture-at");
    PreparedRender job = prepare_render(args.render, true);
    if (!job.scene.camera.is_pinhole())
        fmt::print(stderr,
                   "warning: the viewer flies a perspective pinhole camera; it starts from the "
                   "scene camera's eye and direction\n");
    ViewerStart start{args.render.scene, {}, {}, job.write};
    for (const TableFlag& flag : args.render.table_flags)
        if (flag.cli->count() > 0 && !keys_set(*flag.option))
            start.fixed_flags.emplace_back(flag.option, flag.word);
    const RenderArgs& r = args.render;
    for (const auto& [flag, value] : {std::pair{"--eye", r.eye}, {"--look-at", r.look_at}})
        if (value) start.camera_flags.insert(start.camera_flags.end(), {flag, *value});
    if (r.fov)
        start.camera_flags.insert(start.camera_flags.end(), {"--fov", fmt::format("{}", *r.fov)});
    run.width = job.settings.width;
    run.height = job.settings.height;
    ThreadLimit threads(args.render.threads);
    ViewerSession session(std::move(job.scene), job.settings, std::move(start));
    return run_viewer(session, run);
}

}  // namespace glint
