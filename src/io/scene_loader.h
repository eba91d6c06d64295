#pragma once

#include <string>

#include "core/diagnostics.h"
#include "scene/scene.h"

namespace glint {

// Loads a scene file by its extension: .json (glint's scene format), .gltf / .glb, or .obj.
// A scene without a camera gets one that frames its bounds. Throws InputError on bad input.
Scene load_scene(const std::string& path, Diagnostics& diagnostics);

// The built-in default scene (scenes/default.json, compiled into the binary).
Scene default_scene(Diagnostics& diagnostics);

// A camera looking along −z at the scene's bounds, far enough back to see all of them.
Camera framing_camera(const Scene& scene);

}  // namespace glint
