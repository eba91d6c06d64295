#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace glint {

// A scene file's "render" object: how the file asks to be rendered. The loader keeps it as it
// is, for the render layer to read against its option table (render/render_options.h): the
// settings belong to the job, not to the scene. Empty (null) for files without one.
struct RenderSection {
    nlohmann::json value;
    std::string file;  // for error messages: "scene.json:/render/spp: ..."
};

}  // namespace glint
