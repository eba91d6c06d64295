#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/interrupt.h"
#include "core/error.h"
#include "film/pixel_filter.h"
#include "io/image_io.h"
#include "io/json_fog.h"
#include "io/scene_loader.h"
#include "raster/raster_renderer.h"
#include "render/radiosity_views.h"
#include "render/renderer.h"
#include "trace/integrator.h"
#include "trace/sample_stream.h"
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
    camera.aspect = scene.camera.aspect;
    scene.camera = camera;
}

void apply_setting_overrides(const RenderArgs& args, RenderSettings& s) {
    if (args.width) s.width = *args.width;
    if (args.height) s.height = *args.height;
    if (args.spp) s.samples_per_pixel = *args.spp;
    if (args.max_depth) s.max_depth = *args.max_depth;
    if (args.light_samples) s.light_samples = *args.light_samples;
    if (args.integrator) s.integrator = *args.integrator;
    if (args.shading) s.shading = *args.shading;
    if (args.seed) s.seed = *args.seed;
    if (args.filter) s.filter = *args.filter;
    if (args.sampler) s.sampler = *args.sampler;
    if (args.no_next_event) s.next_event = false;
    if (args.mlt_large_step) s.mlt.large_step_probability = *args.mlt_large_step;
    if (args.mlt_sigma) s.mlt.sigma = *args.mlt_sigma;
    if (args.mlt_bootstrap) s.mlt.bootstrap_samples = *args.mlt_bootstrap;
    if (args.mlt_chains) s.mlt.chains = *args.mlt_chains;
    if (args.patch_size) s.radiosity.patch_size = *args.patch_size;
    if (args.radiosity_threshold) s.radiosity.threshold = *args.radiosity_threshold;
    if (args.radiosity_view) s.radiosity.view = *args.radiosity_view;
    if (args.cull) s.cull = *args.cull;
    s.level_overlay = args.overlay;
    s.level_map = args.map.has_value();
}

void check_method_settings(const RenderArgs& args) {
    if (args.mlt_large_step && !(*args.mlt_large_step >= 0.0f && *args.mlt_large_step <= 1.0f))
        throw InputError("", "--mlt-large-step", "must be between 0 and 1");
    for (auto [value, name] :
         {std::pair{args.mlt_sigma, "--mlt-sigma"}, std::pair{args.patch_size, "--patch-size"},
          std::pair{args.radiosity_threshold, "--radiosity-threshold"}})
        if (value && !(*value > 0.0f && std::isfinite(*value)))
            throw InputError("", name, "must be a positive number");
    for (auto [value, name] : {std::pair{args.mlt_bootstrap, "--mlt-bootstrap"},
                               std::pair{args.mlt_chains, "--mlt-chains"}})
        if (value && *value < 1) throw InputError("", name, "must be at least 1");
}

// Checkpoints sit next to the output (OUTPUT.checkpoint), previews too (OUTPUT.preview.png).
ProgressiveOptions progressive_options(const RenderArgs& args, const Scene& scene,
                                       const ImageWriteOptions& write_options) {
    ProgressiveOptions options;
    if (!args.checkpoint_every && !args.resume && !args.preview_every) return options;
    IntegratorKind kind = parse_integrator(scene.settings.integrator);
    const char* flag = args.resume             ? "--resume"
                       : args.checkpoint_every ? "--checkpoint-every"
                                               : "--preview-every";
    if (kind != IntegratorKind::kPath && kind != IntegratorKind::kLight)
        throw InputError("", flag, "only the path and light integrators render progressively");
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

void add_render_options(CLI::App& cmd, RenderArgs& a) {
    cmd.add_option("scene", a.scene,
                   "Scene file (.json, .gltf, .glb, .obj); default: the built-in scene");
    cmd.add_option("-o,--output", a.output, "Output image: .png (sRGB), .exr or .pfm (linear)")
        ->capture_default_str();
    cmd.add_option("--width", a.width, "Image width in pixels");
    cmd.add_option("--height", a.height, "Image height in pixels");
    cmd.add_option("--spp", a.spp, "Samples per pixel");
    cmd.add_option("--integrator", a.integrator, "Integrator: " + integrator_names());
    cmd.add_option("--shading", a.shading,
                   "Rasterizer shader: phong, gouraud, unlit, ambient, normals, depth, uv");
    cmd.add_option("--fog-eval", a.fog_evaluation,
                   "Where the rasterizer evaluates fog: vertex, coordinate, pixel");
    cmd.add_flag("--png-linear", a.png_linear,
                 "PNG holds clamped linear values, no exposure, tone map or sRGB");
    cmd.add_flag("--dither", a.dither, "Dither before 8-bit PNG output against banding");
    cmd.add_option("--max-depth", a.max_depth,
                   "Maximum depth: Whitted recursion; scattering events of path and light");
    cmd.add_option("--light-samples", a.light_samples, "Shadow rays per area light triangle");
    cmd.add_option("--accel", a.accelerator, "Ray accelerator: bvh, embree, brute-force")
        ->capture_default_str();
    cmd.add_option("--threads", a.threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd.add_option("--seed", a.seed, "Random seed");
    cmd.add_option("--exposure", a.exposure, "Exposure in stops, PNG only")->capture_default_str();
    cmd.add_option("--tonemap", a.tone_map, "PNG tone map: clamp, reinhard, aces")
        ->capture_default_str();
    cmd.add_flag("--exr-half", a.exr_half, "Write EXR channels as half floats");
    cmd.add_option("--eye", a.eye, "Camera position x,y,z");
    cmd.add_option("--look-at", a.look_at, "Point the camera looks at, x,y,z");
    cmd.add_option("--up", a.up, "Camera up direction x,y,z");
    cmd.add_option("--fov", a.fov, "Vertical field of view in degrees");
    cmd.add_option("--filter", a.filter, "Reconstruction filter of path and light: box, gaussian");
    cmd.add_option("--sampler", a.sampler,
                   "Camera samples of path: sobol (scrambled, stratified), independent");
    cmd.add_flag("--no-nee", a.no_next_event,
                 "Path tracing without next-event estimation (BSDF sampling only)");
    cmd.add_option("--checkpoint-every", a.checkpoint_every,
                   "path/light: save the accumulated state to OUTPUT.checkpoint every SECONDS");
    cmd.add_flag("--resume", a.resume, "path/light: continue from OUTPUT.checkpoint");
    cmd.add_option("--preview-every", a.preview_every,
                   "path/light: write the running image to OUTPUT.preview.png every SECONDS");
    cmd.add_option("--mlt-large-step", a.mlt_large_step,
                   "mlt: probability of a large step (a whole new path), default 0.3");
    cmd.add_option("--mlt-sigma", a.mlt_sigma,
                   "mlt: deviation of a small step in primary sample space, default 0.01");
    cmd.add_option("--mlt-bootstrap", a.mlt_bootstrap,
                   "mlt: bootstrap paths that estimate the normalisation, default 100000");
    cmd.add_option("--mlt-chains", a.mlt_chains, "mlt: Markov chains, default 256");
    cmd.add_option("--patch-size", a.patch_size,
                   "radiosity: longest patch edge in scene units (default: extent / 12)");
    cmd.add_option("--radiosity-threshold", a.radiosity_threshold,
                   "radiosity: stop when the unshot power is below this share, default 0.001");
    cmd.add_option("--radiosity-view", a.radiosity_view,
                   "radiosity: show the solution by raster (Gouraud) or raycast");
    cmd.add_option(
        "--cull", a.cull,
        "raster: visibility culling, none, frustum, portals, occluders or all (default)");
    cmd.add_flag("--stats", a.stats, "raster: print the frame's culling statistics");
    cmd.add_option("--stats-json", a.stats_json, "raster: write the culling statistics to FILE");
    cmd.add_flag("--overlay", a.overlay,
                 "raster: draw the portals and anti-portals over the image");
    cmd.add_option("--map", a.map, "raster: write a top-down map of the level's culling to FILE");
    cmd.add_flag("-q,--quiet", a.quiet, "No progress output");
}

int run_render(const RenderArgs& args) {
    Diagnostics diagnostics;
    Scene scene =
        args.scene.empty() ? default_scene(diagnostics) : load_scene(args.scene, diagnostics);
    if (!args.quiet)
        for (const std::string& w : diagnostics.warnings) fmt::print(stderr, "warning: {}\n", w);
    check_method_settings(args);
    apply_setting_overrides(args, scene.settings);
    apply_camera_overrides(args, scene);
    if (args.fog_evaluation)
        scene.fog.evaluation = parse_fog_evaluation(*args.fog_evaluation, "", "--fog-eval");
    if (args.threads < 0) throw InputError("", "--threads", "must not be negative");
    if (args.integrator)
        parse_integrator(*args.integrator);
    else
        parse_integrator(scene.settings.integrator, args.scene, "/render/integrator");
    check_image_fits(scene.settings.width, scene.settings.height, scene.settings.samples_per_pixel);
    if (scene.settings.max_depth < 0) throw InputError("", "--max-depth", "must not be negative");
    if (scene.settings.light_samples < 1)
        throw InputError("", "--light-samples", "must be at least 1");
    AcceleratorKind accelerator = parse_accelerator(args.accelerator);
    if (args.shading)
        parse_raster_shading(*args.shading);
    else
        parse_raster_shading(scene.settings.shading, args.scene, "/render/shading");
    ImageWriteOptions write_options{args.exposure, parse_tone_map(args.tone_map), args.exr_half,
                                    args.png_linear, args.dither};

    if (args.filter)
        parse_pixel_filter(*args.filter);
    else
        parse_pixel_filter(scene.settings.filter, args.scene, "/render/filter");
    if (args.sampler)
        parse_sampler(*args.sampler);
    else
        parse_sampler(scene.settings.sampler, args.scene, "/render/sampler");
    if (args.radiosity_view)
        parse_radiosity_view(*args.radiosity_view);
    else
        parse_radiosity_view(scene.settings.radiosity.view, args.scene, "/render/radiosity/view");
    parse_cull_level(scene.settings.cull);
    if ((args.cull || args.stats || args.stats_json || args.overlay || args.map) &&
        parse_integrator(scene.settings.integrator) != IntegratorKind::kRaster) {
        const char* flag = args.cull      ? "--cull"
                           : args.stats   ? "--stats"
                           : args.overlay ? "--overlay"
                           : args.map     ? "--map"
                                          : "--stats-json";
        throw InputError("", flag, "only the raster integrator culls");
    }
    ProgressiveOptions progressive = progressive_options(args, scene, write_options);

    std::optional<InterruptGuard> interrupts;
    if (!progressive.checkpoint_path.empty() || progressive.preview) interrupts.emplace();
    progressive.stop_requested = [] { return InterruptGuard::requested(); };
    Progress progress("render", Progress::style_for(stderr, args.quiet));
    RenderStatus status;
    Image image = render(scene, args.threads, &progress, accelerator, progressive, &status);
    write_image(args.output, image, write_options);
    if (!status.complete) {
        fmt::print(stderr, "interrupted after {} of {} passes: wrote {}{}\n", status.passes,
                   scene.settings.samples_per_pixel, args.output,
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
