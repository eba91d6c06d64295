#include "trace/camera_rays.h"

namespace glint {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : eye_(camera.eye()), width_(width), height_(height) {
    // Double precision: scenes in millimetres with a far plane thousands of units away lose
    // most float bits in the inverse projection.
    glm::dmat4 clip_from_world = glm::dmat4(camera.clip_from_view(float(width) / float(height))) *
                                 glm::inverse(glm::dmat4(camera.world_from_view));
    world_from_clip_ = glm::inverse(clip_from_world);
}

Ray CameraRays::generate(Vec2 film_position) const {
    double ndc_x = 2.0 * film_position.x / width_ - 1.0;
    double ndc_y = 1.0 - 2.0 * film_position.y / height_;  // image rows go down, NDC y goes up
    glm::dvec4 near_point = world_from_clip_ * glm::dvec4(ndc_x, ndc_y, -1.0, 1.0);
    glm::dvec3 world_near = glm::dvec3(near_point) / near_point.w;
    Ray ray;
    ray.origin = eye_;
    ray.direction = Vec3(glm::normalize(world_near - glm::dvec3(eye_)));
    return ray;
}

}  // namespace glint
