#include <fmt/core.h>

#include <optional>
#include <regex>

#include "app/commands.h"
#include "app/farm_commands.h"
#include "app/level_walk.h"
#include "core/error.h"
#include "core/file_writer.h"
#include "core/named_values.h"
#include "core/thread_limit.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "raster/raster_renderer.h"
#include "render/render_options.h"
#include "visibility/camera_path.h"
#include "visibility/cull_report.h"
#include "visibility/culler.h"
#include "visibility/level_generator.h"

namespace glint {

namespace {

// "frames/%04d.png" → the name of frame n; the pattern must hold exactly one %d (with an
// optional zero-padded width of at most 9: a frame number has at most 10 digits).
std::string frame_name(const std::string& pattern, int n) {
    static const std::regex one_number("^[^%]*%0?[1-9]?d[^%]*$");
    if (!std::regex_match(pattern, one_number))
        throw InputError("", "-o",
                         "expected a pattern with one %d (a width of at most 9), such as "
                         "frames/%04d.png; got '" +
                             pattern + "'");
    std::vector<char> buffer(pattern.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), n);
    return buffer.data();
}

}  // namespace

void add_gen_level_options(CLI::App& cmd, GenLevelArgs& a) {
    cmd.add_option("--rooms", a.rooms, "Rooms in the building")->capture_default_str();
    cmd.add_option("--seed", a.seed, "Random seed")->capture_default_str();
    cmd.add_option("-o,--output", a.output, "Level file (.json)")->capture_default_str();
    cmd.add_flag("--mesh-only", a.mesh_only,
                 "Geometry only: no zones, portals or anti-portals (as a modelled level)");
}

void add_walk_options(CLI::App& cmd, WalkArgs& a) {
    cmd.add_option("level", a.level, "Level file with a camera_path")->required();
    cmd.add_option("--frames", a.frames, "Frames along the path")->capture_default_str();
    cmd.add_option("--stats-json", a.stats_json, "Write every frame's culling statistics to FILE");
    cmd.add_option("-o,--output", a.output_pattern,
                   "Render the frames to files named by a pattern, e.g. frames/%04d.png");
    cmd.add_option("--cull", a.cull, "Culling: none, frustum, portals, occluders, all")
        ->capture_default_str();
    cmd.add_option("--width", a.width, "Frame width in pixels");
    cmd.add_option("--height", a.height, "Frame height in pixels");
    cmd.add_option("--threads", a.threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd.add_option("--part", a.part, "Render frames K, K+N, … only (part K/N of the walk)");
    cmd.add_flag("--mpi", a.mpi, "Render the frames over the ranks of mpirun");
    cmd.add_option("--mpi-timeout", a.mpi_timeout,
                   "Seconds of silence after which an MPI rank counts as lost")
        ->capture_default_str();
    cmd.add_flag("-q,--quiet", a.quiet, "No line per frame");
}

int run_gen_level(const GenLevelArgs& args) {
    if (args.rooms < 1 || args.rooms > 100000)
        throw InputError("", "--rooms", "must be between 1 and 100000");
    prepare_output(args.output);
    nlohmann::ordered_json level = generate_level(args.rooms, args.seed);
    if (args.mesh_only) level = geometry_only(std::move(level));
    write_file(args.output, level.dump(1) + '\n');
    fmt::print(stderr, "wrote {} ({} rooms{})\n", args.output, args.rooms,
               args.mesh_only ? ", geometry only" : "");
    return 0;
}

LevelWalk::LevelWalk(const WalkArgs& args) {
    Diagnostics diagnostics;
    RenderSection section;
    scene_ = load_scene(args.level, diagnostics, &section);
    settings_ = read_render_settings(section);
    if (scene_.level.camera_path.empty())
        throw InputError(args.level, "/camera_path", "the level has no camera path to walk");
    if (args.frames < 1) throw InputError("", "--frames", "must be at least 1");
    if (args.threads < 0) throw InputError("", "--threads", "must not be negative");
    if (args.width) settings_.width = *args.width;
    if (args.height) settings_.height = *args.height;
    if (settings_.width < 1 || settings_.height < 1 || settings_.width > 65536 ||
        settings_.height > 65536)
        throw InputError("", "--width", "the frame size must be 1..65536 on each side");
    frames_ = args.frames;
    cull_ = parse_named(kCullLevelNames, args.cull, "culling", "", "--cull");
    if (args.output_pattern) {
        pattern_ = *args.output_pattern;
        check_image_output(frame_name(pattern_, 0));  // early
    }
    write_ = ImageWriteOptions{settings_.exposure, settings_.tone_map};
    renderer_ = std::make_unique<RasterRenderer>(scene_, settings_.raster());
    culler_ = std::make_unique<VisibilityCuller>(scene_, renderer_->triangle_counts());
}

void LevelWalk::render(int frame, CullStats& stats, Image* image) {
    const float t = frames_ > 1 ? float(frame) / float(frames_ - 1) : 0.0f;
    const Camera camera = camera_on_path(scene_, t);
    const float aspect = float(settings_.width) / float(settings_.height);
    const std::vector<uint8_t>& draw = culler_->cull(camera, aspect, cull_, &stats);
    if (image) *image = renderer_->render(camera, settings_.shading, &draw);
}

std::string LevelWalk::frame_path(int frame) const { return frame_name(pattern_, frame); }

std::string frame_report(int f, const CullStats& stats) {
    return fmt::format(
        "frame {}: {} zones, {} portals, {} occluders; drawn {} objects, {} triangles; {:.3f} ms",
        f, stats.zones_visited, stats.portals_traversed, stats.occluders_used, stats.objects_drawn,
        stats.triangles_drawn, stats.milliseconds);
}

int run_walk(const WalkArgs& args) {
    if (args.part && args.mpi)
        throw InputError("", "--part", "--part and --mpi exclude each other");
    if ((args.part || args.mpi) && args.stats_json)
        throw InputError("", "--stats-json", "is the whole walk's: run it without --part or --mpi");
    if ((args.part || args.mpi) && !args.output_pattern)
        throw InputError("", "-o", "a walk over a farm renders frames: give -o PATTERN");
    if (args.mpi) return walk_with_mpi(args);
    LevelWalk walk(args);
    if (args.stats_json) prepare_output(*args.stats_json);
    ThreadLimit threads(args.threads);
    PartSpec part;
    if (args.part) part = parse_part(*args.part, "--part");
    std::vector<CullStats> frames;
    for (uint32_t f :
         ShareSet::interleaved(0, uint32_t(walk.frames()), part.part, part.parts).shares()) {
        CullStats stats;
        Image image;
        walk.render(int(f), stats, args.output_pattern ? &image : nullptr);
        frames.push_back(stats);
        if (!args.quiet) fmt::print(stderr, "{}\n", frame_report(int(f), stats));
        if (args.output_pattern) {
            std::string name = walk.frame_path(int(f));
            prepare_output(name);
            write_image(name, image, walk.write_options());
        }
    }
    if (args.stats_json) write_cull_stats_json(*args.stats_json, frames);
    return 0;
}

}  // namespace glint
