#include "viewer/viewer_session.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>

#include "core/file_writer.h"
#include "render/method.h"
#include "visibility/camera_path.h"

namespace glint {

namespace {

constexpr float kEyeHeight = 1.7f;           // walk mode, over the floor (levels are in metres)
constexpr float kStepHeight = 0.5f;          // how far up a stair the floor is looked for
constexpr float kLookPerPixel = 0.0025f;     // radians of turn per pixel of mouse motion
constexpr double kPathSecondsPerStep = 2.0;  // playing the path: per segment between its points

std::string shell_word(const std::string& word) {
    static const std::regex plain("[A-Za-z0-9_./,=:+@%-]+");
    if (std::regex_match(word, plain)) return word;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string vec3_word(Vec3 v) { return fmt::format("{},{},{}", v.x, v.y, v.z); }

bool same_view(const Camera& a, const Camera& b) {
    return a.world_from_view == b.world_from_view &&
           a.vertical_fov_degrees == b.vertical_fov_degrees;
}

// What a progressive image depends on besides the camera: another value starts it over.
bool same_image_settings(const RenderSettings& a, const RenderSettings& b) {
    return a.method == b.method && a.width == b.width && a.height == b.height &&
           a.shading == b.shading && a.cull == b.cull && a.level_overlay == b.level_overlay;
}

}  // namespace

ViewerSession::ViewerSession(Scene scene, const RenderSettings& settings, ViewerStart start)
    : scene_(std::move(scene)),
      start_(std::move(start)),
      encoder_(start_.write.exposure, start_.write.tone_map),
      scene_fog_(scene_.fog),
      base_(settings),
      settings_(settings),
      live_(scene_),
      camera_(scene_.camera, scene_.camera.is_pinhole()),
      viewport_width_(settings.width),
      viewport_height_(settings.height) {
    const auto modes = view_modes();
    for (size_t i = 0; i < modes.size(); ++i)
        if (modes[i].method == settings.method &&
            (settings.method != Method::kRaster || modes[i].shading == settings.shading))
            state_.mode = i;
    state_.cull = settings.cull;
    state_.overlay = settings.level_overlay;
    state_.fog_evaluation = scene_fog_.evaluation;
    if (settings.samples_per_pixel > 1) state_.spp = settings.samples_per_pixel;
    const Bounds3 bounds = scene_.finite_bounds();
    const float diagonal = bounds.empty() ? 10.0f : glm::length(bounds.max - bounds.min);
    speed_ = std::clamp(diagonal / 8.0f, 0.05f, 5.0f);
}

void ViewerSession::handle(const InputEvent& e) {
    using Type = InputEvent::Type;
    switch (e.type) {
        case Type::kKeyDown:
            held_.insert(e.key);
            if (e.key == "escape")
                quit_ = true;
            else if (e.key == "f12")
                screenshot_ = true;
            else
                apply_switch_key(e.key, state_, !scene_.level.camera_path.empty());
            if (e.key == "p" && state_.playing) path_time_ = 0.0;
            break;
        case Type::kKeyUp:
            held_.erase(e.key);
            break;
        case Type::kMouseMotion:
            if (e.looking) {
                look_x_ += e.dx;
                look_y_ += e.dy;
            }
            break;
        case Type::kWheel:
            speed_ = std::clamp(speed_ * std::pow(1.25f, e.dy), 1e-3f, 1e4f);
            break;
        case Type::kResize:
            set_viewport(e.width, e.height);
            break;
        case Type::kQuit:
            quit_ = true;
            break;
        case Type::kMinimize:
        case Type::kRestore:
            break;  // the window's: it stops asking for frames
    }
}

void ViewerSession::set_viewport(int width, int height) {
    if (width < 1 || height < 1) return;  // minimised: the last size stays
    viewport_width_ = width;
    viewport_height_ = height;
}

void ViewerSession::update_settings() {
    const ViewMode& mode = state_.view_mode();
    settings_ = base_;
    settings_.method = mode.method;
    settings_.shading = mode.shading;
    settings_.cull = state_.cull;
    settings_.level_overlay = state_.overlay && mode.method == Method::kRaster;
    settings_.level_map = false;
    const float scale = kResolutionScales[state_.scale_step];
    settings_.width = std::max(1, int(std::lround(float(viewport_width_) * scale)));
    settings_.height = std::max(1, int(std::lround(float(viewport_height_) * scale)));
    if (method_info(mode.method).samples == SampleCount::kPasses)
        settings_.samples_per_pixel = state_.spp;
}

void ViewerSession::apply_fog() {
    scene_.fog = state_.fog ? scene_fog_ : FogSettings{};
    scene_.fog.evaluation = state_.fog_evaluation;
    const bool tessellated = scene_.fog.mode != FogMode::kNone &&
                             scene_.fog.evaluation != FogEvaluation::kPixel &&
                             scene_.fog.vertex_tessellation > 0;
    if (tessellated != vertex_fog_tessellated_) live_.rebuild_raster();
    vertex_fog_tessellated_ = tessellated;
}

void ViewerSession::follow_floor() {
    const Vec3 eye = camera_.eye();
    Ray down{eye + Vec3(0.0f, kStepHeight, 0.0f), Vec3(0.0f, -1.0f, 0.0f)};
    Hit hit;
    if (live_.accelerator(AcceleratorKind::kEmbree).intersect(down, hit))
        camera_.set_eye({eye.x, hit.position.y + kEyeHeight, eye.z});
}

const ViewFrame& ViewerSession::advance(double seconds) {
    if (state_.playing) {
        const double duration =
            kPathSecondsPerStep * double(std::max<size_t>(scene_.level.camera_path.size(), 2) - 1);
        path_time_ = std::min(path_time_ + seconds, duration);
        // Not kept as the path makes it: the view must print as --eye/--look-at flags.
        camera_ = FlyCamera(camera_on_path(scene_, float(path_time_ / duration)), false);
        if (path_time_ >= duration) state_.playing = false;
    } else {
        const auto held = [&](const char* key) { return held_.count(key) ? 1.0f : 0.0f; };
        const float step = speed_ * float(seconds) * (held("left shift") ? 4.0f : 1.0f);
        camera_.move((held("d") - held("a")) * step, (held("e") - held("q")) * step,
                     (held("w") - held("s")) * step, state_.walk);
        camera_.turn(look_x_ * kLookPerPixel, -look_y_ * kLookPerPixel);
    }
    look_x_ = look_y_ = 0.0f;
    if (state_.walk) follow_floor();

    update_settings();
    apply_fog();
    scene_.camera = camera_.camera();
    if (!last_camera_ || !same_view(*last_camera_, scene_.camera) ||
        !same_image_settings(last_settings_, settings_) || state_.fog != last_state_.fog ||
        state_.fog_evaluation != last_state_.fog_evaluation)
        live_.restart();
    last_camera_ = scene_.camera;
    last_settings_ = settings_;
    last_state_ = state_;

    const auto begin = std::chrono::steady_clock::now();
    DisplayOutput display{&encoder_, &display_};
    const LiveFrame live = live_.frame(settings_, &display);
    frame_.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    if (!display.encoded) encoder_.encode(*live.image, display_);
    frame_.image = live.image;
    frame_.display = &display_;
    frame_.cull = live.cull;
    frame_.passes = live.passes;
    frame_.converged = live.converged;
    return frame_;
}

Image ViewerSession::map(int size) const {
    if (!live_.raster() || settings_.method != Method::kRaster || scene_.level.zones.empty())
        return {};
    return live_.raster()->map(scene_.camera, float(settings_.width) / float(settings_.height),
                               size);
}

std::string ViewerSession::render_command(const std::string& output) const {
    std::string line = "glint render";
    if (!start_.scene_argument.empty()) line += " " + shell_word(start_.scene_argument);
    for (const auto& [option, word] : start_.fixed_flags)
        if (method_reads(settings_, *option))
            line +=
                " " + std::string(option->flag) + (option->is_switch ? "" : " " + shell_word(word));
    const MethodInfo& method = method_info(settings_.method);
    line += fmt::format(" --integrator {}", method.name);
    if (settings_.method == Method::kRaster) {
        line +=
            fmt::format(" --shading {} --cull {}", name_of(kRasterShadingNames, settings_.shading),
                        name_of(kCullLevelNames, settings_.cull));
        if (settings_.level_overlay) line += " --overlay";
    }
    if (method.samples == SampleCount::kPasses || frame_.passes > 1)
        line += fmt::format(" --spp {}", std::max<uint32_t>(frame_.passes, 1));
    line += fmt::format(" --width {} --height {}", settings_.width, settings_.height);
    if (camera_.moved())
        line += fmt::format(" --eye {} --look-at {} --up 0,1,0 --fov {}", vec3_word(camera_.eye()),
                            vec3_word(camera_.target()), camera_.fov());
    else
        for (const std::string& word : start_.camera_flags) line += " " + shell_word(word);
    if (scene_fog_.enabled() && !state_.fog) line += " --no-fog";
    if (scene_.fog.mode != FogMode::kNone && settings_.method == Method::kRaster)
        line += fmt::format(" --fog-eval {}", name_of(kFogEvaluationNames, scene_.fog.evaluation));
    return line + " -o " + shell_word(output);
}

std::string ViewerSession::screenshot(const std::string& png) const {
    prepare_output(png);
    write_image(png, *frame_.image, start_.write);
    if (frame_.image->content == ImageContent::kRadiance) {
        const std::string exr = std::filesystem::path(png).replace_extension(".exr").string();
        write_image(exr, *frame_.image, start_.write);
    }
    return render_command(png);
}

}  // namespace glint
