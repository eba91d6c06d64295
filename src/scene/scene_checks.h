#pragma once

#include "scene/scene.h"

namespace glint {

// The largest coordinate glint accepts, in any unit: a float there still resolves 64 units, and
// every renderer (Embree's ray validity included) works well inside it. Keep scenes within
// ±10⁶ for sub-millimetre precision at metre scale.
inline constexpr float kMaxCoordinate = 1e9f;

// Throws InputError when the camera, a light, a transform or an object's bounds holds a value
// that is not finite or lies beyond ±kMaxCoordinate; the renderers never see such a scene.
void check_scene_coordinates(const Scene& scene);

}  // namespace glint
