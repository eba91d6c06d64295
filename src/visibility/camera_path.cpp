#include "visibility/camera_path.h"

#include <algorithm>

namespace glint {

Camera camera_on_path(const Scene& scene, float t) {
    const std::vector<CameraPathPoint>& path = scene.level.camera_path;
    const float x = std::clamp(t, 0.0f, 1.0f) * float(path.size() - 1);
    const size_t i = std::min(size_t(x), path.size() - 1), j = std::min(i + 1, path.size() - 1);
    const float u = x - float(i);
    const Vec3 eye = glm::mix(path[i].eye, path[j].eye, u);
    const Vec3 at = glm::mix(path[i].look_at, path[j].look_at, u);
    Vec3 up(0, 1, 0);
    if (glm::length(glm::cross(at - eye, up)) < 1e-6f * glm::length(at - eye)) up = Vec3(0, 0, 1);
    Camera camera = Camera::look_at(eye, at, up, scene.camera.vertical_fov_degrees);
    camera.near_clip = scene.camera.near_clip;
    camera.far_clip = scene.camera.far_clip;
    return camera;
}

}  // namespace glint
