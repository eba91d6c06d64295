#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/render_section.h"
#include "scene/scene.h"

namespace glint {

// glint's native scene format, documented in docs/scene-format.md. Relative paths inside it
// resolve against the scene file's folder (`base_dir` for text loaded from memory).
// The file's "render" object goes to `render` when given (its "background" is the scene's).
void load_json_scene(const std::string& path, Scene& scene, Diagnostics& diagnostics,
                     RenderSection* render = nullptr);
void load_json_scene_from_string(const std::string& text, const std::string& source_name,
                                 const std::string& base_dir, Scene& scene,
                                 Diagnostics& diagnostics, RenderSection* render = nullptr);

}  // namespace glint
