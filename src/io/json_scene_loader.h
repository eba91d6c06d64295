#pragma once

#include <string>

#include "core/diagnostics.h"
#include "scene/scene.h"

namespace glint {

// glint's native scene format, documented in docs/scene-format.md. Relative paths inside it
// resolve against the scene file's folder (`base_dir` for text loaded from memory).
void load_json_scene(const std::string& path, Scene& scene, Diagnostics& diagnostics);
void load_json_scene_from_string(const std::string& text, const std::string& source_name,
                                 const std::string& base_dir, Scene& scene,
                                 Diagnostics& diagnostics);

}  // namespace glint
