#pragma once

#include "core/math.h"

namespace glint {

// A pinhole perspective camera. View space is right-handed, y up, looking down −z.
struct Camera {
    Mat4 world_from_view{1.0f};
    float vertical_fov_degrees = 45.0f;
    float near_clip = 0.01f;
    float far_clip = 10000.0f;

    static Camera look_at(Vec3 eye, Vec3 target, Vec3 up, float vertical_fov_degrees);

    Vec3 eye() const { return Vec3(world_from_view[3]); }
    Mat4 view_from_world() const { return glm::inverse(world_from_view); }
    // OpenGL convention: clip z in [−w, w] between the near and far planes.
    Mat4 clip_from_view(float image_aspect) const;
};

}  // namespace glint
