#pragma once

#include <span>
#include <string>

#include "render/render_settings.h"
#include "scene/fog_settings.h"

namespace glint {

// What the viewer can show: a method, and for the rasterizer its shading model.
struct ViewMode {
    const char* name;
    Method method;
    RasterShading shading = RasterShading::kPhong;
};

std::span<const ViewMode> view_modes();

// Everything the viewer's keys switch; the camera is the session's.
struct ViewState {
    size_t mode = 0;  // in view_modes()
    bool fog = true;  // the scene's fog (when it has any)
    FogEvaluation fog_evaluation = FogEvaluation::kPixel;
    CullLevel cull = CullLevel::kAll;
    bool overlay = false;  // portals and anti-portals over raster frames
    bool map = false;      // the top-down culling map as an inset
    bool panel = true;
    bool walk = false;     // the eye stays at eye height over the floor below it
    bool playing = false;  // along the level's camera path
    int scale_step = 0;    // the render's size is the window's × kResolutionScales[scale_step]
    int spp = 256;         // progressive methods: passes accumulated while the camera is still

    const ViewMode& view_mode() const { return view_modes()[mode]; }
};

inline constexpr float kResolutionScales[] = {1.0f, 0.75f, 0.5f, 0.25f};

// A key the viewer reacts to and what it does, for the panel's help and the README.
struct KeyBinding {
    const char* keys;
    const char* action;
};
std::span<const KeyBinding> key_bindings();

// Applies a key press that switches something (not the held movement keys); false for a key
// that does nothing here.
bool apply_switch_key(const std::string& key, ViewState& state, bool has_path);

}  // namespace glint
