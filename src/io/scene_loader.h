#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/render_section.h"
#include "scene/scene.h"

namespace glint {

// Loads a scene file by its extension: .json (glint's scene format), .gltf / .glb, or .obj.
// A scene without a camera gets one that frames its bounds. Throws InputError on bad input. A
// glint scene's "render" object goes to `render` when given.
Scene load_scene(const std::string& path, Diagnostics& diagnostics,
                 RenderSection* render = nullptr);

// The built-in default scene (scenes/default.json, compiled into the binary).
Scene default_scene(Diagnostics& diagnostics, RenderSection* render = nullptr);

// A camera that sees the scene's whole bounds, looking at their centre: through the open side of
// a room or a Cornell box, horizontally; a closed object from a three-quarter view above.
Camera framing_camera(const Scene& scene);

}  // namespace glint
