#pragma once

#include <cstdint>

#include "core/math.h"

namespace glint {

// A hit on one shape, in that shape's object space.
struct ShapeHit {
    float t = kInfinity;
    Vec3 geometric_normal{0.0f};  // object space, not normalised, points to the front side
    Vec2 uv{0.0f};                // surface parameterisation (barycentrics for triangles)
    uint32_t primitive = 0;       // triangle index within a mesh
};

}  // namespace glint
