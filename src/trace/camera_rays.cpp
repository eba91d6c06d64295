#include "trace/camera_rays.h"

#include "shading/sampling.h"

namespace glint {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : camera_(camera),
      world_from_view_directions_(glm::dmat3(camera.world_from_view)),
      eye_(camera.eye()),
      width_(width),
      height_(height) {
    // Double precision: scenes in millimetres with a far plane thousands of units away lose
    // most float bits in the inverse projection.
    glm::dmat4 clip_from_world = glm::dmat4(camera.clip_from_view(float(width) / float(height))) *
                                 glm::inverse(glm::dmat4(camera.world_from_view));
    world_from_clip_ = glm::inverse(clip_from_world);
}

Ray CameraRays::generate(Vec2 film_position, Vec2 lens_sample) const {
    const double ndc_x = 2.0 * film_position.x / width_ - 1.0;
    const double ndc_y = 1.0 - 2.0 * film_position.y / height_;  // rows go down, NDC y goes up
    Ray ray;
    if (camera_.projection == Projection::kEquirectangular) {
        const double longitude = ndc_x * glm::pi<double>(),
                     latitude = ndc_y * 0.5 * glm::pi<double>();
        const glm::dvec3 view(std::cos(latitude) * std::sin(longitude), std::sin(latitude),
                              -std::cos(latitude) * std::cos(longitude));
        ray.origin = eye_;
        ray.direction = Vec3(glm::normalize(world_from_view_directions_ * view));
        return ray;
    }
    auto unproject = [&](double ndc_z) {
        const glm::dvec4 p = world_from_clip_ * glm::dvec4(ndc_x, ndc_y, ndc_z, 1.0);
        return glm::dvec3(p) / p.w;
    };
    const glm::dvec3 near_point = unproject(-1.0);
    if (camera_.projection == Projection::kOrthographic) {
        ray.origin = Vec3(near_point);
        ray.direction = Vec3(glm::normalize(unproject(1.0) - near_point));
        return ray;
    }
    const glm::dvec3 eye(eye_);
    glm::dvec3 direction = glm::normalize(near_point - eye);
    if (camera_.aperture_radius > 0.0f) {
        // The point of the plane in focus this pixel sees through the lens centre, seen from
        // a point of the aperture: everything on that plane stays sharp.
        const glm::dvec3 forward = -world_from_view_directions_[2];
        const double along = glm::dot(direction, glm::normalize(forward));
        const glm::dvec3 focus = eye + direction * (double(camera_.focus_distance) / along);
        const Vec2 disk = sample_concentric_disk(lens_sample) * camera_.aperture_radius;
        const glm::dvec3 origin =
            eye + world_from_view_directions_ * glm::dvec3(disk.x, disk.y, 0.0);
        ray.origin = Vec3(origin);
        ray.direction = Vec3(glm::normalize(focus - origin));
        return ray;
    }
    ray.origin = eye_;
    ray.direction = Vec3(direction);
    return ray;
}

}  // namespace glint
