#pragma once

#include <string>
#include <vector>

#include "glint/scene.h"
#include "io/render_section.h"
#include "scene/scene.h"

namespace glint::api {

// A public Scene's state: glint's scene, the render settings its file asks for, and what
// loading warned.
struct Scene::Impl {
    glint::Scene scene;
    RenderSection render;
    std::vector<std::string> warnings;
};

}  // namespace glint::api
