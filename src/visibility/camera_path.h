#pragma once

#include "scene/camera.h"
#include "scene/scene.h"

namespace glint {

// The camera at `t` in [0, 1] along the level's camera path (which must not be empty): eye and
// target interpolated linearly between the path's points, the same time per segment, with the
// scene camera's field of view and clip planes (up is +y, or +z where the view is vertical).
Camera camera_on_path(const Scene& scene, float t);

}  // namespace glint
