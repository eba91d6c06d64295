#pragma once

#include <cstdint>

#include "core/math.h"
#include "scene/material.h"

namespace glint {

// The closest hit of a ray with the scene, in world space.
struct Hit {
    float t = kInfinity;  // ray parameter; the distance when the direction is unit length
    Vec3 position{0.0f};
    Vec3 geometric_normal{0.0f};  // unit, on the shape's front side
    Vec3 shading_normal{0.0f};    // unit; interpolated vertex normal where a mesh has them
    // Both sets of texture coordinates (set 0 of an analytic shape: its own parameters) and
    // the vertex colour, for the material's textures.
    SurfaceCoordinates surface;
    Vec4 tangent{0.0f};  // world space, w = handedness; zero where the mesh has none
    int32_t material = 0;
    uint32_t instance = 0;
    uint32_t primitive = 0;
    bool front_face = true;  // the ray arrived from the side the geometric normal points to
};

}  // namespace glint
