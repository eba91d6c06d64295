#include <fmt/core.h>

#include <sstream>

#include "app/commands.h"
#include "core/error.h"
#include "io/image_io.h"
#include "io/json_fog.h"
#include "io/scene_loader.h"
#include "raster/raster_renderer.h"
#include "trace/integrator.h"
#include "trace/renderer.h"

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
    cmd.add_option("--max-depth", a.max_depth, "Maximum ray depth (reflections and refractions)");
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
    cmd.add_flag("-q,--quiet", a.quiet, "No progress output");
}

int run_render(const RenderArgs& args) {
    Diagnostics diagnostics;
    Scene scene =
        args.scene.empty() ? default_scene(diagnostics) : load_scene(args.scene, diagnostics);
    if (!args.quiet)
        for (const std::string& w : diagnostics.warnings) fmt::print(stderr, "warning: {}\n", w);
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

    Progress progress("render", Progress::style_for(stderr, args.quiet));
    Image image = render(scene, args.threads, &progress, accelerator);
    write_image(args.output, image, write_options);
    if (!args.quiet) fmt::print(stderr, "wrote {}\n", args.output);
    return 0;
}

}  // namespace glint
