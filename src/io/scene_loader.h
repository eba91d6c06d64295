#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "io/render_section.h"
#include "scene/scene.h"

namespace glint {

// Light the user gives on top of the file's (the command line's --env, --env-intensity,
// --env-rotation and --background): replaces the file's environment and background.
struct LightingOverrides {
    std::optional<std::string> environment_map;
    float environment_intensity = 1.0f;
    float environment_rotation_degrees = 0.0f;
    std::optional<Color> background;
};

// Loads a scene file by its extension: .json (glint's scene format), .gltf / .glb, or .obj.
// A scene without a camera gets one that frames its bounds; one without any light, after the
// overrides, a uniform white sky (announced). Throws InputError on bad input. A glint scene's
// "render" object goes to `render` when given.
Scene load_scene(const std::string& path, Diagnostics& diagnostics, RenderSection* render = nullptr,
                 const LightingOverrides& lighting = {});

// The built-in default scene (scenes/default.json, compiled into the binary).
Scene default_scene(Diagnostics& diagnostics, RenderSection* render = nullptr,
                    const LightingOverrides& lighting = {});

// A camera that sees the scene's whole bounds, looking at their centre: through the open side of
// a room or a Cornell box, horizontally; a closed object from a three-quarter view above.
Camera framing_camera(const Scene& scene);

}  // namespace glint
