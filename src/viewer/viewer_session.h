#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "film/tone_map.h"
#include "io/image_io.h"
#include "render/live_view.h"
#include "render/render_options.h"
#include "scene/scene.h"
#include "viewer/fly_camera.h"
#include "viewer/input_event.h"
#include "viewer/view_state.h"

namespace glint {

// How a session started: the scene as `glint render` names it and the settings flags it was
// given, so a view can be written out as the `glint render` command that reproduces it.
struct ViewerStart {
    std::string scene_argument;  // empty: the built-in scene
    // The command line's render flags that the keys don't set: each is passed on where the
    // method shown reads it.
    std::vector<std::pair<const RenderOption*, std::string>> fixed_flags;
    // The camera flags it was given (--eye X …): the start view, until the camera moves.
    std::vector<std::string> camera_flags;
    ImageWriteOptions write;
};

// What the last frame showed and what it took (the panel's figures).
struct ViewFrame {
    const Image* image = nullptr;
    // The image for the window: 8-bit sRGB with the start's exposure and tone map (raster
    // frames encode it as they are drawn).
    const std::vector<uint8_t>* display = nullptr;
    std::optional<CullStats> cull;
    uint32_t passes = 0;
    bool converged = true;
    double render_ms = 0.0;  // culling + drawing (or tracing) the frame
    std::string error;       // a mode this view cannot show (the camera's projection): why
};

// The viewer without a window: the scene, the camera the keys fly, the switches, and frames
// rendered through LiveView. Everything here is a pure function of the events it is handed and
// the time steps, so a recorded session replays exactly.
class ViewerSession {
  public:
    ViewerSession(Scene scene, const RenderSettings& settings, ViewerStart start);
    ViewerSession(const ViewerSession&) = delete;
    ViewerSession& operator=(const ViewerSession&) = delete;

    void handle(const InputEvent& event);
    // The window's drawable size; the render's is this × the resolution scale.
    void set_viewport(int width, int height);
    // Moves the camera by `seconds` of held keys (or along the path) and renders the frame.
    const ViewFrame& advance(double seconds);

    bool quit_requested() const { return quit_; }
    bool screenshot_requested() { return std::exchange(screenshot_, false); }
    const ViewState& state() const { return state_; }
    const ViewFrame& last_frame() const { return frame_; }
    const RenderSettings& settings() const { return settings_; }
    const Scene& scene() const { return scene_; }
    float speed() const { return speed_; }
    const ImageWriteOptions& write_options() const { return start_.write; }
    // The map inset of the last raster frame (empty otherwise).
    Image map(int size) const;

    // Writes the last frame to `png` (and, for radiance, beside it as .exr) and returns the
    // `glint render` command line that renders the same image to `png`.
    std::string screenshot(const std::string& png) const;
    std::string render_command(const std::string& output) const;

  private:
    void update_settings();
    void apply_fog();
    void follow_floor();

    Scene scene_;
    ViewerStart start_;
    DisplayEncoder encoder_;
    std::vector<uint8_t> display_;
    FogSettings scene_fog_;  // the fog as loaded, for the fog switch
    RenderSettings base_, settings_;
    LiveView live_;
    FlyCamera camera_;
    ViewState state_;
    std::set<std::string> held_;
    float look_x_ = 0.0f, look_y_ = 0.0f;  // mouse motion since the last frame (pixels)
    float speed_ = 1.0f;                   // scene units per second
    double path_time_ = 0.0;               // seconds along the camera path
    int viewport_width_, viewport_height_;
    bool quit_ = false, screenshot_ = false;
    bool vertex_fog_tessellated_ = false;  // what the rasterizer's triangles were built for
    std::optional<Camera> last_camera_;
    RenderSettings last_settings_;
    ViewState last_state_;
    ViewFrame frame_;
};

}  // namespace glint
