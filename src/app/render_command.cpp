#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/farm_commands.h"
#include "app/interrupt.h"
#include "core/error.h"
#include "core/file_writer.h"
#include "core/named_values.h"
#include "core/thread_limit.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "render/method.h"
#include "render/method_limits.h"
#include "render/render_options.h"
#include "render/renderer.h"
#include "visibility/cull_report.h"

namespace glint {

namespace {

Vec3 parse_vec3(const std::string& text, const std::string& option) {
    std::istringstream in(text);
    Vec3 v;
    char comma1 = 0, comma2 = 0;
    in >> v.x >> comma1 >> v.y >> comma2 >> v.z;
    std::string rest;
    if (!in || comma1 != ',' || comma2 != ',' || (in >> rest) || !is_finite(v))
        throw InputError("", option, "expected three finite numbers x,y,z, got '" + text + "'");
    return v;
}

LightingOverrides lighting_overrides(const RenderArgs& args) {
    LightingOverrides lighting;
    if (!(args.environment_intensity >= 0.0f && std::isfinite(args.environment_intensity)))
        throw InputError("", "--env-intensity", "must be a finite number, not negative");
    if (!std::isfinite(args.environment_rotation))
        throw InputError("", "--env-rotation", "must be finite (degrees)");
    if ((args.environment_intensity != 1.0f || args.environment_rotation != 0.0f) &&
        !args.environment_map)
        throw InputError("", "--env-intensity", "--env-intensity and --env-rotation need --env");
    lighting.environment_map = args.environment_map;
    lighting.environment_intensity = args.environment_intensity;
    lighting.environment_rotation_degrees = args.environment_rotation;
    if (args.background) {
        Vec3 c = parse_vec3(*args.background, "--background");
        if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f)
            throw InputError("", "--background", "radiance must not be negative");
        lighting.background = c;
    }
    return lighting;
}

// Command-line camera flags replace only what they name; the rest comes from the scene's camera
// (or the framing camera of a scene that has none).
void apply_camera_overrides(const RenderArgs& args, Scene& scene) {
    if (!args.eye && !args.look_at && !args.up && !args.fov) return;
    const Mat4& m = scene.camera.world_from_view;
    Vec3 eye = Vec3(m[3]), forward = -glm::normalize(Vec3(m[2])), up = glm::normalize(Vec3(m[1]));
    Vec3 target = eye + forward;
    if (args.eye) eye = parse_vec3(*args.eye, "--eye");
    target =
        args.look_at ? parse_vec3(*args.look_at, "--look-at") : (args.eye ? eye + forward : target);
    if (args.up) up = parse_vec3(*args.up, "--up");
    if (glm::length(target - eye) == 0.0f)
        throw InputError("", "--look-at", "is the same point as the eye");
    if (glm::length(glm::cross(target - eye, up)) == 0.0f)
        throw InputError("", "--up", "is parallel to the viewing direction");
    float fov = args.fov.value_or(scene.camera.vertical_fov_degrees);
    if (!(fov > 0.0f && fov < 180.0f))
        throw InputError("", "--fov", "must be between 0 and 180 degrees");
    Camera camera = Camera::look_at(eye, target, up, fov);
    camera.near_clip = scene.camera.near_clip;
    camera.far_clip = scene.camera.far_clip;
    scene.camera = camera;
}

// The command line's table flags over the scene file's settings; a flag the method does not
// read is an error (it would be silently dropped otherwise).
void apply_table_flags(const RenderArgs& args, RenderSettings& settings) {
    for (const TableFlag& flag : args.table_flags) {
        if (flag.cli->count() == 0) continue;
        const RenderOption& o = *flag.option;
        if (o.is_switch)
            o.set(settings, OptionInput(o.switch_value ? "true" : "false", o.flag));
        else
            o.set(settings, OptionInput(flag.word, o.flag));
    }
    for (const TableFlag& flag : args.table_flags)
        if (flag.cli->count() > 0 && !method_reads(settings, *flag.option))
            throw InputError(
                "", flag.option->flag,
                std::string("not used by integrator '") + method_info(settings.method).name + "'");
}

// Flags whose work only some methods can do: say so instead of dropping them.
void check_method_support(const RenderArgs& args, const MethodInfo& method) {
    const char* progressive = args.resume             ? "--resume"
                              : args.checkpoint_every ? "--checkpoint-every"
                              : args.preview_every    ? "--preview-every"
                                                      : nullptr;
    if (progressive && !method.progressive && !(args.mpi && args.resume))
        throw InputError("", progressive,
                         "only the " + methods_where(&MethodInfo::progressive) +
                             " integrators render progressively");
    const char* culling = args.stats        ? "--stats"
                          : args.stats_json ? "--stats-json"
                          : args.overlay    ? "--overlay"
                          : args.map        ? "--map"
                                            : nullptr;
    if (culling && !method.culls)
        throw InputError("", culling,
                         "only the " + methods_where(&MethodInfo::culls) + " integrator culls");
}

// Checkpoints sit next to the output (OUTPUT.checkpoint), previews too (OUTPUT.preview.png).
ProgressiveOptions progressive_options(const RenderArgs& args,
                                       const ImageWriteOptions& write_options) {
    ProgressiveOptions options;
    if (!args.checkpoint_every && !args.resume && !args.preview_every) return options;
    for (auto [value, name] : {std::pair{args.checkpoint_every, "--checkpoint-every"},
                               std::pair{args.preview_every, "--preview-every"}})
        if (value && !(*value >= 0.0 && std::isfinite(*value)))
            throw InputError("", name, "must be a number of seconds ≥ 0");
    if (args.checkpoint_every || args.resume) {
        options.checkpoint_path = args.output + ".checkpoint";
        options.checkpoint_every = args.checkpoint_every.value_or(-1.0);
        options.resume = args.resume;
    }
    if (args.preview_every) {
        std::string preview =
            std::filesystem::path(args.output).replace_extension().string() + ".preview.png";
        options.preview_every = *args.preview_every;
        options.preview = [preview, write_options](const Image& image) {
            write_image(preview, image, write_options);
        };
    }
    return options;
}

}  // namespace

void add_table_flags(CLI::App& cmd, RenderArgs& a, std::initializer_list<std::string_view> except) {
    a.table_flags.reserve(render_options().size());
    for (const RenderOption& o : render_options()) {
        if (!o.flag || std::find(except.begin(), except.end(), o.flag) != except.end()) continue;
        TableFlag& flag = a.table_flags.emplace_back(TableFlag{&o, nullptr, {}});
        flag.cli =
            o.is_switch ? cmd.add_flag(o.flag, o.help) : cmd.add_option(o.flag, flag.word, o.help);
    }
}

void add_render_options(CLI::App& cmd, RenderArgs& a) {
    cmd.add_option(
        "scene", a.scene,
        "Scene file (.json, .gltf, .glb, .obj, .ply, .pbrt); default: the built-in scene");
    cmd.add_option("-o,--output", a.output, "Output image: .png (sRGB), .exr or .pfm (linear)")
        ->capture_default_str();
    add_table_flags(cmd, a);
    cmd.add_option("--fog-eval", a.fog_evaluation,
                   "Where the rasterizer evaluates fog: " + names_of(kFogEvaluationNames));
    cmd.add_flag("--no-fog", a.no_fog, "Render without the scene's fog");
    cmd.add_flag("--png-linear", a.png_linear,
                 "PNG holds clamped linear values, no exposure, tone map or sRGB");
    cmd.add_flag("--dither", a.dither, "Dither before 8-bit PNG output against banding");
    cmd.add_option("--threads", a.threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd.add_flag("--exr-half", a.exr_half, "Write EXR channels as half floats");
    cmd.add_option("--eye", a.eye, "Camera position x,y,z");
    cmd.add_option("--look-at", a.look_at, "Point the camera looks at, x,y,z");
    cmd.add_option("--up", a.up, "Camera up direction x,y,z");
    cmd.add_option("--fov", a.fov, "Vertical field of view in degrees");
    cmd.add_option("--env", a.environment_map,
                   "Environment map lighting the scene: equirectangular .hdr, .exr or .pfm");
    cmd.add_option("--env-intensity", a.environment_intensity, "Scale of the environment map")
        ->capture_default_str();
    cmd.add_option("--env-rotation", a.environment_rotation,
                   "Turn of the environment map about +y, degrees (+x towards -z)")
        ->capture_default_str();
    cmd.add_option("--background", a.background,
                   "Constant radiance R,G,B of rays that leave the scene (without --env)");
    cmd.add_option(
        "--checkpoint-every", a.checkpoint_every,
        "Progressive methods: save the accumulated state to OUTPUT.checkpoint every SECONDS");
    cmd.add_flag("--resume", a.resume, "Progressive methods: continue from OUTPUT.checkpoint");
    cmd.add_option(
        "--preview-every", a.preview_every,
        "Progressive methods: write the running image to OUTPUT.preview.png every SECONDS");
    cmd.add_flag("--stats", a.stats, "raster: print the frame's culling statistics");
    cmd.add_option("--stats-json", a.stats_json, "raster: write the culling statistics to FILE");
    cmd.add_flag("--overlay", a.overlay,
                 "raster: draw the portals and anti-portals over the image");
    cmd.add_option("--map", a.map, "raster: write a top-down map of the level's culling to FILE");
    cmd.add_option("--part", a.part,
                   "Render part K/N of the job (K from 0) to a film (-o PART.glintfilm) for glint "
                   "merge");
    cmd.add_option("--first-pass", a.first_pass,
                   "With --part: the job is passes FIRST..spp-1, extending a finished render");
    cmd.add_flag("--mpi", a.mpi, "Render over the ranks of mpirun, rank 0 writing the output");
    cmd.add_option("--mpi-timeout", a.mpi_timeout,
                   "Seconds of silence after which an MPI rank counts as lost")
        ->capture_default_str();
    cmd.add_flag("-q,--quiet", a.quiet, "No progress output");
}

PreparedRender prepare_render(const RenderArgs& args, bool report) {
    Diagnostics diagnostics;
    RenderSection section;
    const LightingOverrides lighting = lighting_overrides(args);
    PreparedRender job{args.scene.empty() ? default_scene(diagnostics, &section, lighting)
                                          : load_scene(args.scene, diagnostics, &section, lighting),
                       {},
                       {},
                       {}};
    Scene& scene = job.scene;
    RenderSettings& settings = job.settings;
    settings = read_render_settings(section);
    apply_table_flags(args, settings);
    report_unused_render_keys(section, settings, diagnostics);
    report_method_limits(scene, settings, diagnostics);
    if (report && !args.quiet)
        for (const std::string& w : diagnostics.warnings) fmt::print(stderr, "warning: {}\n", w);
    settings.level_overlay = args.overlay;
    settings.level_map = args.map.has_value();
    apply_camera_overrides(args, scene);
    if (args.no_fog) scene.fog = FogSettings{};
    if (args.fog_evaluation)
        scene.fog.evaluation = parse_named(kFogEvaluationNames, *args.fog_evaluation,
                                           "fog evaluation", "", "--fog-eval");
    if (args.threads < 0) throw InputError("", "--threads", "must not be negative");
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    check_method_support(args, method_info(settings.method));
    check_crop(settings);
    check_aovs(settings);
    if ((args.part || args.mpi) && (settings.aovs != 0 || !settings.crop.whole()))
        throw InputError("", settings.aovs ? "--aov" : "--crop",
                         std::string("not with ") + (args.mpi ? "--mpi" : "--part") +
                             " (a farm's films hold whole images of the colour alone)");
    job.write = ImageWriteOptions{settings.exposure, settings.tone_map, args.exr_half,
                                  args.png_linear, args.dither};
    job.progressive = progressive_options(args, job.write);
    return job;
}

int run_render(const RenderArgs& args) {
    if (args.part && args.mpi)
        throw InputError("", "--part", "--part and --mpi exclude each other");
    if (args.first_pass > 0 && !args.part)
        throw InputError("", "--first-pass", "extends a job by parts: needs --part");
    if (args.part || args.mpi) check_farm_flags(args);
    if (args.mpi) return render_with_mpi(args);
    PreparedRender job = prepare_render(args, true);
    if (args.part) return render_part(args, job);
    const RenderSettings& settings = job.settings;
    const MethodInfo& method = method_info(settings.method);
    ProgressiveOptions& progressive = job.progressive;
    // Every output is checked before the render, not after minutes of it.
    check_image_output(args.output, settings.aovs != 0);
    if (args.map) check_image_output(*args.map);
    if (args.stats_json) prepare_output(*args.stats_json);
    if (!progressive.checkpoint_path.empty()) prepare_output(progressive.checkpoint_path);
    ThreadLimit threads(args.threads);

    // A render stopped by Ctrl-C or kill finishes its pass (or round, or shot) and writes the
    // image so far (and its checkpoint, when asked), then exits 130.
    std::optional<InterruptGuard> interrupts;
    if (method.interruptible) interrupts.emplace();
    progressive.stop_requested = [] { return InterruptGuard::requested(); };
    Progress progress("render", Progress::style_for(stderr, args.quiet));
    RenderStatus status;
    const RenderOutput rendered =
        render_with_aovs(job.scene, settings, &progress, progressive, &status);
    write_image(args.output, rendered.image, job.write, rendered.layers);
    if (!status.complete) {
        fmt::print(stderr, "interrupted after {}: wrote {}{}\n", status.done, args.output,
                   progressive.checkpoint_path.empty()
                       ? ""
                       : "; --resume continues from " + progressive.checkpoint_path);
        return 130;
    }
    if (!args.quiet && !status.report.empty()) fmt::print(stderr, "{}\n", status.report);
    if (status.cull) {
        if (args.stats) fmt::print(stderr, "{}", format_cull_stats(*status.cull));
        if (args.stats_json) write_cull_stats_json(*args.stats_json, {*status.cull});
    }
    if (status.level_map) write_image(*args.map, *status.level_map, ImageWriteOptions{});
    if (!args.quiet) fmt::print(stderr, "wrote {}\n", args.output);
    return 0;
}

}  // namespace glint
