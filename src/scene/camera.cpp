#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace glint {

Camera Camera::look_at(Vec3 eye, Vec3 target, Vec3 up, float vertical_fov_degrees) {
    Camera camera;
    camera.world_from_view = glm::inverse(glm::lookAtRH(eye, target, up));
    camera.vertical_fov_degrees = vertical_fov_degrees;
    return camera;
}

// Pixels are square: the view is as wide as the image's shape makes it at this vertical field.
Mat4 Camera::clip_from_view(float image_aspect) const {
    if (projection == Projection::kOrthographic) {
        const float half_height = 0.5f * ortho_height, half_width = half_height * image_aspect;
        return glm::orthoRH_NO(-half_width, half_width, -half_height, half_height, near_clip,
                               far_clip);
    }
    return glm::perspectiveRH_NO(glm::radians(vertical_fov_degrees), image_aspect, near_clip,
                                 far_clip);
}

}  // namespace glint
