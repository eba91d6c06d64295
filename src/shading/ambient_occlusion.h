#pragma once

#include "scene/scene.h"

namespace glint {

// How far ambient occlusion looks for occluders: the setting, or (0) a tenth of the diagonal of
// the scene's finite bounds (1 for a scene without any).
inline float ambient_occlusion_radius(const Scene& scene, float setting) {
    if (setting > 0.0f) return setting;
    const Bounds3 bounds = scene.finite_bounds();
    const float diagonal = bounds.empty() ? 0.0f : glm::length(bounds.extent());
    return diagonal > 0.0f ? 0.1f * diagonal : 1.0f;
}

}  // namespace glint
